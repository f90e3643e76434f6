// Runs long C++ work (a run, a render) without holding Python's GIL, yet answers Ctrl-C.
//
// The work runs on a worker thread. The calling thread releases the GIL and wakes every
// kPollInterval to take it briefly: it lets Python handle pending signals (Ctrl-C raises
// KeyboardInterrupt there, as in any Python code) and calls `poll` (the progress callback).
// When either raises, `interrupt` is set so that the work stops at its next step (a run then
// writes a consistent run directory, exactly as the CLI does on Ctrl-C), the worker is
// joined, and the Python exception is raised. Exceptions of the work itself (InputError, ...)
// are rethrown on the calling thread, where pybind11 translates them.
#pragma once

#include <atomic>
#include <chrono>
#include <exception>
#include <functional>
#include <future>

#include <pybind11/pybind11.h>

namespace packsim::python {

inline constexpr std::chrono::milliseconds kPollInterval{50};

template <class Work>
auto run_releasing_gil(Work&& work, std::atomic<bool>& interrupt, const std::function<void()>& poll = {})
    -> decltype(work()) {
  namespace py = pybind11;
  auto future = std::async(std::launch::async, std::forward<Work>(work));
  for (;;) {
    std::future_status state;
    {
      py::gil_scoped_release release;
      state = future.wait_for(kPollInterval);
    }
    std::exception_ptr python_error;
    if (PyErr_CheckSignals() != 0) {
      python_error = std::make_exception_ptr(py::error_already_set());
    } else if (poll) {
      try {
        poll();
      } catch (...) {
        python_error = std::current_exception();
      }
    }
    if (python_error) {
      interrupt.store(true);
      {
        py::gil_scoped_release release;
        future.wait();
      }
      std::rethrow_exception(python_error);
    }
    if (state == std::future_status::ready) return future.get();
  }
}

}  // namespace packsim::python
