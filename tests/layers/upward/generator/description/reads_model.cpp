// Layer-check fixture: a description source. Its own layer and the layers it uses are fine;
// the model layer sits above it.
#include "generator/description/robot_description.hpp"
#include "generator/symbolic/rotation.hpp"
#include "support/input_error.hpp"
#include "generator/model/kinematic_model.hpp"
