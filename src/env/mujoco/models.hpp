#pragma once
// Embedded MJCF models of the four robots (re-authored from the facts of Gymnasium's v4 assets; see
// docs/envs.md). Internal to the env layer.
#include <string>

namespace finerl::mjcf {
std::string ant();
std::string half_cheetah();
std::string hopper();
std::string walker2d();
}  // namespace finerl::mjcf
