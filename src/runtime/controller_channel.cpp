#include "runtime/controller_channel.hpp"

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
  if (threaded) {
    worker_ = std::make_unique<LockstepWorker<ControlRequest, ControlResponse>>(
        [this](const ControlRequest& request) { return step(request); }, mode, delay + 1,
        kHandoffSpinIterations, cpus > 0 ? cpus : cpus_of_this_process());
  }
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

ControlResponse ControllerChannel::step(const ControlRequest& request) {
  if (hook_) hook_(request.period_index);
  return stack_->step(request);
}

}  // namespace aerowrench::runtime
