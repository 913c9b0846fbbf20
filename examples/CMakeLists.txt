# Small programs that show the library's use. Built with the project (and run by CTest), and
# also on their own against an installed auvsim:
#   cmake -S examples -B build-examples -DCMAKE_PREFIX_PATH=<prefix> && cmake --build build-examples
cmake_minimum_required(VERSION 3.25)
if(NOT TARGET auvsim::auvsim)
  project(auvsim_examples LANGUAGES CXX)
  set(CMAKE_CXX_STANDARD 20)
  set(CMAKE_CXX_STANDARD_REQUIRED ON)
  find_package(auvsim REQUIRED)
  enable_testing()
  set(AUVSIM_EXAMPLE_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../data" CACHE PATH
      "Folder with vehicles/ and scenarios/ for the examples' default inputs")
else()
  set(AUVSIM_EXAMPLE_DATA_DIR "${CMAKE_SOURCE_DIR}/data")
endif()

foreach(example embed_controller run_case)
  add_executable(example_${example} ${example}.cpp)
  target_link_libraries(example_${example} PRIVATE auvsim::auvsim)
  target_compile_definitions(example_${example} PRIVATE
    AUVSIM_EXAMPLE_DATA_DIR="${AUVSIM_EXAMPLE_DATA_DIR}")
  if(TARGET auvsim_warnings)
    target_link_libraries(example_${example} PRIVATE auvsim_warnings)
  endif()
  add_test(NAME example.${example} COMMAND example_${example})
endforeach()

# A campaign from code (the campaign library, target auvsim::campaign).
add_executable(example_campaign_in_code campaign_in_code.cpp)
target_link_libraries(example_campaign_in_code PRIVATE auvsim::campaign)
target_compile_definitions(example_campaign_in_code PRIVATE
  AUVSIM_EXAMPLE_DATA_DIR="${AUVSIM_EXAMPLE_DATA_DIR}")
if(TARGET auvsim_warnings)
  target_link_libraries(example_campaign_in_code PRIVATE auvsim_warnings)
endif()
add_test(NAME example.campaign_in_code COMMAND example_campaign_in_code)
