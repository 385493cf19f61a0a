// placeholder: being written
#include "granhydro/io/checkpoint.hpp"
