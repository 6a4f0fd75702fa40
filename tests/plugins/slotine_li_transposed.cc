// slotine_li_transposed: Slotine-Li with the regressor's rows transposed in the adaptation law (the comment at the top of slotine_li.cc says how).
#define WRONG_REGRESSOR_TRANSPOSED
#include "slotine_li.cc"
