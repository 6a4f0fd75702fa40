// exercise_drop with a misspelt declared read ("z_cff" for the derived column z_cf): every door
// refuses it before the run (exit 2), naming the column and the columns there are.
#define DROP_NAME exercise_drop_misspelt_read
#define DROP_CF_READ "z_cff"
#include "exercise_drop.cc"
