// The reproduction's reports: Tables 4 and 5 with the paper's values beside ours (plain text
// for the terminal, markdown for docs/reproduction.md), fin activity, the claims, metrics.json.
#pragma once

#include <string>
#include <vector>

#include "auvsim/io/profile_file.hpp"
#include "auvsim/paper/claims.hpp"
#include "auvsim/paper/paper_tables.hpp"
#include "auvsim/paper/study.hpp"

namespace auvsim::paper {

/// Tables 4 and 5 side by side, plain text.
std::string tables_text(const Profile& profile, const std::vector<CaseResult>& results,
                        const PaperTables& paper);

/// This profile's section of docs/reproduction.md: tables, fin activity, claims.
std::string markdown_section(const Profile& profile, const std::vector<CaseResult>& results,
                             const PaperTables& paper, const std::vector<ClaimCheck>& claims);

/// metrics.json: ours and the paper's per case and family.
std::string metrics_json(const Profile& profile, const std::vector<CaseResult>& results,
                         const PaperTables& paper);

/// The whole generated docs/reproduction.md: its preamble, every profile's section, then the
/// hand-written analysis read from notes_path.
std::string reproduction_document(const std::vector<std::string>& sections,
                                  const std::string& notes_path);

}  // namespace auvsim::paper
