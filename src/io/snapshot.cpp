// placeholder: being written
#include "granhydro/io/snapshot.hpp"
