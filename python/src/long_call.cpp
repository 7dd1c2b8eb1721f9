#include "long_call.h"

#include <chrono>
#include <exception>
#include <future>
#include <optional>
#include <thread>

#include "partsynth/core/error.h"

namespace py = pybind11;

namespace partsynth::python {

void ProgressRelay::watch(const Progress& counter, const std::string& stage, bool stoppable) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    counter_ = &counter;
    stage_ = stage;
    stoppable_ = stoppable;
  }
  hook_(stage, counter.count(), counter.total());
  std::lock_guard<std::mutex> lock(mutex_);
  if (stoppable_ && stop_) counter_->request_stop();
}

void ProgressRelay::unwatch() {
  std::string stage;
  long count = 0, total = 0;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!counter_) return;
    stage = stage_, count = counter_->count(), total = counter_->total();
    counter_ = nullptr;
  }
  hook_(stage, count, total);
}

void ProgressRelay::check_stop() const {
  if (stop_) throw Cancelled("stopped on request");
}

bool ProgressRelay::read(std::string& stage, long& count, long& total) const {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!counter_) return false;
  stage = stage_;
  count = counter_->count();
  total = counter_->total();
  return true;
}

void ProgressRelay::request_stop() {
  std::lock_guard<std::mutex> lock(mutex_);
  stop_ = true;
  if (counter_ && stoppable_) counter_->request_stop();
}

void run_long_call(const py::object& callback, const std::function<void(ProgressRelay&)>& work) {
  // Everything below is touched only with the GIL held (by either thread), hence serialized.
  std::optional<py::error_already_set> raised;  // from the callback or Ctrl-C
  std::string last_stage;
  long last_count = -1;
  ProgressRelay* relay_ptr = nullptr;
  const auto call = [&](const std::string& stage, long count, long total) {
    if (raised || callback.is_none() || (stage == last_stage && count == last_count)) return;
    last_stage = stage;
    last_count = count;
    try {
      const py::object r = callback(stage, total > 0 ? std::min(count, total) : count, total);
      if (r.ptr() == Py_False) relay_ptr->request_stop();
    } catch (py::error_already_set& e) {
      raised.emplace(std::move(e));
      relay_ptr->request_stop();
    }
  };
  ProgressRelay relay([&](const std::string& stage, long count, long total) {
    py::gil_scoped_acquire gil;  // the worker's stage boundaries
    call(stage, count, total);
  });
  relay_ptr = &relay;
  std::exception_ptr failure;
  std::promise<void> finished;
  std::future<void> done = finished.get_future();
  std::thread worker;
  {
    py::gil_scoped_release release;
    worker = std::thread([&] {
      try {
        work(relay);
      } catch (...) {
        failure = std::current_exception();
      }
      finished.set_value();
    });
  }
  for (;;) {
    bool over = false;
    {
      py::gil_scoped_release release;
      over = done.wait_for(std::chrono::milliseconds(100)) == std::future_status::ready;
    }
    if (over) break;
    if (raised) continue;
    if (PyErr_CheckSignals() != 0) {
      raised.emplace();  // fetches the KeyboardInterrupt
      relay.request_stop();
      continue;
    }
    std::string stage;
    long count = 0, total = 0;
    if (relay.read(stage, count, total)) call(stage, count, total);
  }
  {
    py::gil_scoped_release release;
    worker.join();
  }
  if (raised) {
    raised->restore();  // the caller's exception wins over the Cancelled it caused
    throw py::error_already_set();
  }
  if (failure) std::rethrow_exception(failure);
}

}  // namespace partsynth::python
