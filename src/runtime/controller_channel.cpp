#include "runtime/controller_channel.hpp"

#include <stdexcept>

namespace aerowrench::runtime {
namespace {

// Spin budget of each hybrid wait (~30 ns each): a woken worker answers within ~1 µs, and a
// longer spin only delays running the step on the sim thread when the worker is not there.
constexpr int kHandoffSpinIterations = 50;

}  // namespace

ControllerChannel::ControllerChannel(std::unique_ptr<ControllerStack> stack, bool threaded,
                                     HandoffMode mode, int delay, int cpus,
                                     const std::function<void(int)>& hook)
    : stack_(std::move(stack)), hook_(hook) {
  const int run_cpus = cpus > 0 ? cpus : cpus_of_this_process();
  const std::string cpu_count = std::to_string(run_cpus) + (run_cpus == 1 ? " CPU" : " CPUs");
  if (!threaded) {
    handoff_ = "sim thread (controller_thread false)";
    return;
  }
  if (mode == HandoffMode::kSpin && run_cpus < 2) {
    spin_fell_back_ = true;
    handoff_ = "sim thread (spin with " + cpu_count + ": fell back)";
    return;
  }
  worker_ = std::make_unique<LockstepWorker<ControlRequest, ControlResponse>>(
      [this](const ControlRequest& request) { return step(request); }, mode, delay + 1,
      kHandoffSpinIterations, run_cpus);
  if (mode == HandoffMode::kHybrid && run_cpus < 2) {
    handoff_ = "sim thread (hybrid with " + cpu_count + ")";
  } else if (mode == HandoffMode::kHybrid && !worker_->may_use_thread()) {
    handoff_ = "sim thread (hybrid without compute delay)";
  } else if (mode == HandoffMode::kHybrid) {
    handoff_ = "sim thread (hybrid: steps cheaper than a hand-off)";
  } else {
    handoff_ = std::string("thread (") + to_string(mode) + ")";
  }
}

std::string ControllerChannel::handoff() const {
  if (worker_ && worker_->may_use_thread() && !worker_->steps_on_sim_thread()) {
    return "thread (hybrid)";
  }
  return handoff_;
}

void ControllerChannel::submit(const ControlRequest& request) {
  if (worker_) {
    worker_->submit(request);
  } else {
    inline_.push_back(step(request));
  }
}

ControlResponse ControllerChannel::receive() {
  if (worker_) return worker_->receive();
  ControlResponse r = inline_.front();
  inline_.pop_front();
  return r;
}

const control::Vec6& ControllerChannel::estimate(const ControlRequest& request) {
  if (worker_) throw std::logic_error("ControllerChannel::estimate: the stack runs on a thread");
  return stack_->estimate(request);
}

ControlResponse ControllerChannel::step(const ControlRequest& request) {
  if (hook_) hook_(request.period_index);
  return stack_->step(request);
}

}  // namespace aerowrench::runtime
