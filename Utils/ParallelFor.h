#ifndef RAPTOR_PARALLEL_FOR_H
#define RAPTOR_PARALLEL_FOR_H

#include <condition_variable>
#include <mutex>
#include <thread>
#include <vector>

namespace RAPTOR {

/// A fixed pool of worker threads for loops over time instances. run(count, body) calls
/// body(index, worker) once for every index in [0, count), spread over the pool and the calling
/// thread (worker 0), and returns when all are done. The threads are created once, in the
/// constructor; a pool of 1 runs everything on the calling thread.
class ParallelFor {
  public:
    explicit ParallelFor(int threads);
    ~ParallelFor();
    ParallelFor(const ParallelFor&) = delete;
    ParallelFor& operator=(const ParallelFor&) = delete;

    int threads() const { return threads_; }

    /// Any callable body(index, worker); no std::function, so a call allocates nothing.
    template <class Body>
    void run(int count, Body& body) {
        run_erased(
            count,
            [](void* context, int index, int worker) {
                (*static_cast<Body*>(context))(index, worker);
            },
            &body);
    }
    template <class Body>
    void run(int count, Body&& body) {
        run(count, body);
    }

  private:
    using Invoke = void (*)(void*, int, int);
    void run_erased(int count, Invoke invoke, void* context);
    void work(int worker);
    void take_indices(int worker);

    int threads_;
    std::vector<std::thread> pool_;
    std::mutex mutex_;
    std::condition_variable start_, done_;
    Invoke invoke_ = nullptr;
    void* context_ = nullptr;
    int count_ = 0, next_ = 0, finished_ = 0, generation_ = 0, busy_ = 0;
    bool stop_ = false;
};

}  // namespace RAPTOR

#endif
