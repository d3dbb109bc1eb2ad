#pragma once
// InputError is declared at the bottom (the plants validate their settings
// with it); the scene and command-line layers include it from here.

#include "model/input_error.hpp"
