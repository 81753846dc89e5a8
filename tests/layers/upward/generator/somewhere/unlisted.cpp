#include "support/input_error.hpp"  // layer-check fixture: a directory in no layer
