// Messages a user acts on: a file that cannot be read says why (not "syntax error").
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "auvsim/core/error.hpp"
#include "auvsim/io/vehicle_file.hpp"
#include "file_edit_support.hpp"

namespace auvsim {
namespace {

namespace fs = std::filesystem;

TEST(MessagesTest, FileThatCannotBeReadSaysWhyNotSyntax) {
  const fs::path dir = fs::temp_directory_path() / "auvsim_messages_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "file") << "x";
  const auto message_of = [](const std::string& path) -> std::string {
    try {
      (void)load_vehicle(path);
    } catch (const InputError& error) {
      return error.what();
    }
    return "";
  };
  // A path through a file, and a file whose reading fails even for root.
  for (const auto& [path, reason] :
       {std::pair<std::string, std::string>{(dir / "file" / "v.toml").string(), "Not a directory"},
        {"/proc/self/mem", "Input/output error"}}) {
    const std::string message = message_of(path);
    EXPECT_EQ(message, path + ": could not be read: " + reason);
    EXPECT_EQ(message.find("syntax"), std::string::npos) << message;
  }
  EXPECT_EQ(message_of((dir / "missing.toml").string()),
            (dir / "missing.toml").string() + ": file not found");
}

}  // namespace
}  // namespace auvsim
