// placeholder: being written
#include "granhydro/io/config_file.hpp"
