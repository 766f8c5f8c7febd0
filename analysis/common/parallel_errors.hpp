#pragma once
// An exception thrown inside an OpenMP loop would end the program (std::terminate). Each iteration
// runs through ParallelErrors::run, which keeps the first exception; rethrow() raises it after the loop,
// so bad input found inside a run still exits 2 with its message.
#include <exception>
#include <mutex>

namespace smcv::analysis {

class ParallelErrors {
 public:
  template <class Body>
  void run(Body&& body) noexcept {
    try {
      body();
    } catch (...) {
      std::lock_guard<std::mutex> lock(mutex_);
      if (!first_) first_ = std::current_exception();
    }
  }
  void rethrow() const {
    if (first_) std::rethrow_exception(first_);
  }

 private:
  std::mutex mutex_;
  std::exception_ptr first_;
};

}  // namespace smcv::analysis
