#pragma once
// The controller stack behind one interface, on its own thread (a LockstepWorker) or inline on
// the sim thread: submit request k, later receive response k, in order.

#include <deque>
#include <functional>
#include <memory>
#include <string>

#include "runtime/controller_stack.hpp"
#include "runtime/lockstep_worker.hpp"

namespace aerowrench::runtime {

class ControllerChannel {
 public:
  // threaded: a worker with `mode` and room for delay + 1 requests in flight; cpus: the CPUs the
  // run may count on (0: the process's affinity mask). With fewer than 2, kHybrid starts no
  // thread (lockstep_worker.hpp) and kSpin none either: two threads spinning on one core are
  // 70–280× slower (lockstep_worker.hpp's table), and the steps run on the sim thread in the same
  // order (same results). `hook` (may hold an empty function) runs on the controller's thread
  // before every step.
  ControllerChannel(std::unique_ptr<ControllerStack> stack, bool threaded, HandoffMode mode,
                    int delay, int cpus, const std::function<void(int)>& hook);

  void submit(const ControlRequest& request);
  // A request follows shortly (see LockstepWorker::prepare).
  void prepare() {
    if (worker_) worker_->prepare();
  }
  int in_flight() const {
    return worker_ ? worker_->in_flight() : static_cast<int>(inline_.size());
  }
  ControlResponse receive();
  // The stack's estimate for `request` before it is submitted (ControllerStack::estimate); only
  // without a worker thread (std::logic_error otherwise).
  const control::Vec6& estimate(const ControlRequest& request);

  // Where the controller steps ran so far: "thread (spin)", "thread (futex)", "thread (hybrid)"
  // (its worker took steps), or "sim thread" with the reason ("controller_thread false", "hybrid
  // with 1 CPU", "hybrid without compute delay", "hybrid: steps cheaper than a hand-off", "spin
  // with 1 CPU: fell back"), for summary.json.
  std::string handoff() const;
  // kSpin was asked for and fell back to the sim thread (fewer than 2 CPUs).
  bool spin_fell_back() const { return spin_fell_back_; }

 private:
  ControlResponse step(const ControlRequest& request);

  std::unique_ptr<ControllerStack> stack_;
  const std::function<void(int)>& hook_;
  std::deque<ControlResponse> inline_;
  std::unique_ptr<LockstepWorker<ControlRequest, ControlResponse>> worker_;
  std::string handoff_;
  bool spin_fell_back_ = false;
};

}  // namespace aerowrench::runtime
