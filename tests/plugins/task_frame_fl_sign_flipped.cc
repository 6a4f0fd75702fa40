// task_frame_fl_sign_flipped: the task-frame law with R^T where R belongs (the comment at the top of task_frame_fl.cc says how).
#define WRONG_DECOUPLING_SIGN
#include "task_frame_fl.cc"
