#pragma once
// The milliseconds of a stage's steps, as a stage returns them (named, in the order run);
// the pipeline puts them in the frame's stats. Stages never see the stats themselves.
#include <string>
#include <utility>
#include <vector>

namespace inkline {

using StageTimes = std::vector<std::pair<std::string, double>>;

}  // namespace inkline
