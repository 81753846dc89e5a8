// The branches of a kinematic tree in the analysis reports (text and Markdown): which branch
// each joint belongs to, which joints of another branch couple with a failed joint, and under
// which design values that cross-branch coupling vanishes. Empty for a serial chain.
#pragma once

#include "generator/analysis/failure_analysis.hpp"

#include <string>

namespace recoverdyn::analysis {

std::string branches_text(const AnalysisReport& r);                             // after the table
std::string cross_branch_text(const AnalysisReport& r, const FailureAnalysis& f);  // per failure
std::string branches_markdown(const AnalysisReport& r);
std::string cross_branch_markdown(const AnalysisReport& r, const FailureAnalysis& f);
// " (branch arm_b)" for a coordinate of a tree with several branches, else "".
std::string branch_suffix(const AnalysisReport& r, int coordinate);
// One line per branch: its best sacrifice candidate of the ranking ("" for one branch).
std::string sacrifice_by_branch(const AnalysisReport& r, const FailureAnalysis& f);

}  // namespace recoverdyn::analysis
