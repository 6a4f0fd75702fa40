// pid_half_kd: the PID with its derivative gain halved (the comment at the top of pid.cc says how).
#define WRONG_HALF_KD
#include "pid.cc"
