#include "core/deep_stack.h"

#include <pthread.h>

#include <condition_variable>
#include <exception>
#include <mutex>

namespace jz {

namespace {

thread_local bool tOnDeepStack = false;

// One worker for the process, never destroyed (it waits for work until the process ends): a
// thread per call cost ~140 us of CPU for mapping and unmapping the stack, more than most of
// the Boolean operations it carries.
class Worker {
 public:
  Worker() {
    pthread_attr_t attr;
    if (pthread_attr_init(&attr) != 0) return;
    pthread_t thread{};
    if (pthread_attr_setstacksize(&attr, kDeepStackBytes) == 0 &&
        pthread_create(&thread, &attr, &Worker::main, this) == 0) {
      pthread_detach(thread);
      ok_ = true;
    }
    pthread_attr_destroy(&attr);
  }

  [[nodiscard]] bool ok() const { return ok_; }

  void run(const std::function<void()>& fn) {
    std::lock_guard<std::mutex> turn(callers_);  // one job at a time
    std::unique_lock<std::mutex> lock(m_);
    job_ = &fn;
    error_ = nullptr;
    done_ = false;
    wake_.notify_one();
    finished_.wait(lock, [&] { return done_; });
    if (error_) std::rethrow_exception(error_);
  }

 private:
  static void* main(void* self) {
    tOnDeepStack = true;
    static_cast<Worker*>(self)->loop();
    return nullptr;
  }

  void loop() {
    std::unique_lock<std::mutex> lock(m_);
    for (;;) {
      wake_.wait(lock, [&] { return job_ != nullptr; });
      const std::function<void()>* job = job_;
      lock.unlock();
      std::exception_ptr error;
      try {
        (*job)();
      } catch (...) {
        error = std::current_exception();
      }
      lock.lock();
      job_ = nullptr;
      error_ = error;
      done_ = true;
      finished_.notify_one();
    }
  }

  bool ok_ = false;
  std::mutex callers_, m_;
  std::condition_variable wake_, finished_;
  const std::function<void()>* job_ = nullptr;
  std::exception_ptr error_;
  bool done_ = false;
};

}  // namespace

void runOnDeepStack(const std::function<void()>& fn) {
  if (tOnDeepStack) {  // already there (a Boolean operation built from others)
    fn();
    return;
  }
  static Worker* const worker = new Worker;  // lives as long as the process
  if (!worker->ok()) {
    fn();  // no thread to be had: the caller's stack, as before
    return;
  }
  worker->run(fn);
}

}  // namespace jz
