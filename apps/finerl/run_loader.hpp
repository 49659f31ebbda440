#pragma once
// Loading a trained run for evaluation/rendering (see run_setup.hpp).
#include "run_setup.hpp"
