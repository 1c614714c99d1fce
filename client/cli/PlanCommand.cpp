#include <unistd.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <iomanip>
#include <iostream>
#include <ostream>

#include "client/Client.h"
#include "client/cli/CliCommands.h"
#include "common/tools/MatrixPathFile.h"
#include "client/cli/ProgressPrinter.h"
#include "client/cli/ResultJson.h"

namespace rmpd {

namespace {

// Written by the signal handler, read by the waiting loop: a lock-free atomic is async-signal-safe.
std::atomic<bool> interrupted{false};
static_assert(std::atomic<bool>::is_always_lock_free);

extern "C" void onInterrupt(int) {
  interrupted.store(true);
}

msg::PlanRequest toRequest(const CliArguments& args) {
  msg::PlanRequest request;
  request.scene = args.scene;
  request.sceneVersion = args.sceneVersion.value_or(0);
  request.planner = args.planner;
  request.start = args.start;
  request.goal = args.goal;
  // Checked when the arguments were parsed: this only converts.
  if (!args.goalPose.empty())
    request.goalPose = poseTargetFromValues(args.goalPose, args.approachAxis, 0.0, 0.0, "--goal-pose");
  request.instances = args.instances;
  request.timeBudget = args.timeBudget;
  request.objective = msg::objectiveFromString(args.objective).value_or(Objective::LENGTH);
  request.seed = args.seed;
  request.postProcess = args.postProcess;
  request.clearanceMargin = args.clearanceMargin;
  request.server = args.server;
  return request;
}

/** Waits for the result; the first Ctrl-C sends a Cancel and keeps waiting for the server's
 * CANCELLED, so that an interrupted plan still ends with exactly one answer. */
msg::PlanResult awaitResult(Client& client, Client::PendingPlan& pending, std::ostream& err) {
  interrupted.store(false);
  const auto previous = std::signal(SIGINT, onInterrupt);
  bool cancelSent = false;
  while (pending.result.wait_for(std::chrono::milliseconds(50)) != std::future_status::ready) {
    if (interrupted.load() && !cancelSent) {
      err << "rmpd: interrupted, cancelling request " << pending.requestId << '\n';
      client.cancel(pending.requestId);
      cancelSent = true;
    }
  }
  std::signal(SIGINT, previous);
  return pending.result.get();
}

void printText(const msg::PlanResult& r, double roundTrip, std::ostream& out) {
  out << msg::toString(r.status);
  if (!r.message.empty()) out << ": " << r.message;
  out << '\n';
  out << "  server " << r.serverId << ", scene " << r.scene << '@' << r.sceneVersion << ", instances "
      << r.instancesSolved << '/' << r.instancesRun << " solved\n";
  out << std::setprecision(6) << "  length " << r.length << ", qsmt " << r.qsmt << ", clearance ";
  if (r.clearance >= 0.0)
    out << r.clearance;
  else
    out << "unknown";
  out << ", collision checks " << r.collisionChecks << " (" << r.postProcessingChecks << " post-processing)\n";
  out << "  planning " << r.planningTime << " s, server " << r.serverTime << " s, round trip " << roundTrip
      << " s\n";
  out << "  path: " << r.path.size() << " states\n";
}

}  // namespace

int runPlan(const CliArguments& args, std::ostream& out, std::ostream& err) {
  // Declared before the client: its receive thread, which shows progress, ends first.
  ProgressPrinter progress(err, &err == &std::cerr && isatty(STDERR_FILENO) == 1);
  Client client(clientOptions(args));
  const auto sent = std::chrono::steady_clock::now();
  Client::PendingPlan pending;
  msg::PlanResult result;
  try {
    Client::FeedbackCallback onFeedback;
    if (args.progress) onFeedback = [&progress](const msg::PlanFeedback& f) { progress.show(f); };
    pending = client.submit(toRequest(args), std::move(onFeedback));
    result = awaitResult(client, pending, err);
    progress.finish();
  } catch (const ServiceUnavailable& e) {
    progress.finish();
    if (args.json) out << planFailureJson("UNAVAILABLE", e.what()) << '\n';
    err << "rmpd: " << e.what() << '\n';
    return CLI_UNAVAILABLE;
  }
  const double roundTrip = std::chrono::duration<double>(std::chrono::steady_clock::now() - sent).count();

  int exit = result.status == msg::PlanStatus::SOLVED ? CLI_OK : CLI_NOT_SOLVED;
  if (!args.outFile.empty()) {
    if (result.status == msg::PlanStatus::SOLVED) {
      try {
        writeMatrixPath(args.outFile, result.path);
      } catch (const std::exception& e) {
        err << "rmpd: " << e.what() << '\n';
        exit = CLI_BAD_INPUT;
      }
    } else {
      err << "rmpd: no path to write to " << args.outFile << " (" << msg::toString(result.status) << ")\n";
    }
  }
  if (args.json) {
    out << planResultJson(result) << '\n';
  } else {
    printText(result, roundTrip, out);
    if (exit == CLI_OK && !args.outFile.empty()) out << "  written to " << args.outFile << '\n';
  }
  return exit;
}

}  // namespace rmpd
