#pragma once
// What the report knows of the paper (Liu et al., When2com, CVPR 2020; SPEC section 11): the methods'
// row names, the tables' row order, and the published figures that a reproduction is compared with.
#include <string>
#include <vector>

#include "mapsim/report/run.hpp"

namespace mapsim::report {

// The paper's row name of a benchmark method ("nocom" -> "OccDeg"); an unknown name is returned as is.
std::string paper_name(const std::string& method);

// A row's name: the method's own label (results.json), else paper_name; with " (reference code)" for
// the released code's variant.
std::string row_name(const MethodFigures& m);

// The method's row in the paper's tables of `case_name`: smaller first; unknown methods sort last.
int paper_rank(const std::string& case_name, const std::string& method);

// The run's methods in the paper's row order of its case, each reference-variant row after its paper row.
std::vector<const MethodFigures*> methods_in_paper_order(const BenchRun& run);

// A case as the tables and plots name it: "mrms" -> "MRMS", "shapes" -> "3D shapes".
std::string case_label(const std::string& case_name);

// The paper's figures of one case as a BenchRun with no folder (figures absent from the paper are NaN).
// Its `methods` are only those the paper reports for that case.
BenchRun paper_run(const std::string& case_name);

}  // namespace mapsim::report
