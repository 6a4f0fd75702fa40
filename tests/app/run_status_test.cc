// The outcome of a run -> status and exit code: the table of docs/user/command-line.md ("Exit codes and failure
// behaviour"), case by case, including the precedences where two things went wrong at once.
#include "app/run_status.h"

#include <csignal>

#include <gtest/gtest.h>

namespace robosim::app {
namespace {

TEST(RunStatus, EachOutcomeHasTheDocumentedStatusAndCode) {
  RunOutcome ok;
  EXPECT_EQ(runStatus(ok).status, "ok");
  EXPECT_EQ(runStatus(ok).exit_code, 0);
  EXPECT_EQ(runStatus(ok).error, "");

  RunOutcome failed_check;
  failed_check.failed_checks = 1;
  EXPECT_EQ(runStatus(failed_check).status, "checks_failed");
  EXPECT_EQ(runStatus(failed_check).exit_code, 0) << "without --check a failed check still exits 0";
  failed_check.check = true;
  EXPECT_EQ(runStatus(failed_check).exit_code, 1);

  RunOutcome skipped;
  skipped.required_skipped = 2;
  skipped.check = true;
  EXPECT_EQ(runStatus(skipped).status, "incomplete") << "a check the defaults evaluate, skipped: unverified";
  EXPECT_EQ(runStatus(skipped).exit_code, 1);

  RunOutcome diverged;
  diverged.run_failure = "diverged at t = 1 s";
  diverged.failed_checks = 3;
  diverged.check = true;
  EXPECT_EQ(runStatus(diverged).status, "simulation_failed");
  EXPECT_EQ(runStatus(diverged).error, "diverged at t = 1 s");
  EXPECT_EQ(runStatus(diverged).exit_code, 3);

  RunOutcome evaluation;
  evaluation.evaluation_error = "evaluation failed: x";
  EXPECT_EQ(runStatus(evaluation).status, "simulation_failed");
  EXPECT_EQ(runStatus(evaluation).exit_code, 3);

  RunOutcome output;
  output.output_error = "cannot write log.csv: No space left on device";
  output.failed_checks = 1;
  output.check = true;
  EXPECT_EQ(runStatus(output).status, "output_failed");
  EXPECT_EQ(runStatus(output).error, output.output_error);
  EXPECT_EQ(runStatus(output).exit_code, 4) << "an output failure is more urgent than a failed check";

  diverged.output_error = "cannot write final.png";
  EXPECT_EQ(runStatus(diverged).status, "simulation_failed");
  EXPECT_EQ(runStatus(diverged).exit_code, 4) << "what was computed could not all be written";
}

TEST(RunStatus, AnInterruptedRunSaysWhereAndExitsWithTheSignal) {
  RunOutcome simulating;
  simulating.interrupted = true;
  simulating.stop_signal = SIGINT;
  simulating.run_failure = "interrupted by SIGINT at t = 0.5 s of trial 1";
  simulating.output_error = "cannot write log.csv";
  EXPECT_EQ(runStatus(simulating).status, "interrupted");
  EXPECT_EQ(runStatus(simulating).error, simulating.run_failure);
  EXPECT_EQ(runStatus(simulating).exit_code, 130) << "the signal wins over an output failure";

  RunOutcome writing;
  writing.stop_signal = SIGTERM;
  EXPECT_EQ(runStatus(writing).status, "interrupted");
  EXPECT_EQ(runStatus(writing).error, "interrupted by SIGTERM while writing the outputs");
  EXPECT_EQ(runStatus(writing).exit_code, 143);

  RunOutcome evaluating;
  evaluating.stop_signal = SIGINT;
  evaluating.stop_phase = "evaluating the checks";
  EXPECT_EQ(runStatus(evaluating).error, "interrupted by SIGINT while evaluating the checks");
  EXPECT_EQ(runStatus(evaluating).exit_code, 130);
}

TEST(RunStatus, ATimedOutRunIsItsOwnStatusWithExit124) {
  RunOutcome simulating;
  simulating.interrupted = true;
  simulating.timed_out_s = 2.5;
  simulating.run_failure = "timed out after 2.5 s (--timeout) at t = 0.5 s of trial 1";
  EXPECT_EQ(runStatus(simulating).status, "timed_out");
  EXPECT_EQ(runStatus(simulating).error, simulating.run_failure);
  EXPECT_EQ(runStatus(simulating).exit_code, kExitTimedOut);
  EXPECT_EQ(kExitTimedOut, 124);

  RunOutcome evaluating;
  evaluating.timed_out_s = 2.5;
  evaluating.stop_phase = "evaluating the checks";
  EXPECT_EQ(runStatus(evaluating).error, "timed out after 2.5 s (--timeout) while evaluating the checks");
  EXPECT_EQ(runStatus(evaluating).status, "timed_out");
}

}  // namespace
}  // namespace robosim::app
