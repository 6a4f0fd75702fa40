// kinematic_task_frame_printed_20: the kinematic law as 004 prints it, eq. (20) (the comment at the top of kinematic_task_frame.cc says how).
#define WRONG_PRINTED_LAW_20
#include "kinematic_task_frame.cc"
