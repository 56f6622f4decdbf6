#include "ParallelFor.h"

#include "RaptorError.h"

namespace RAPTOR {

ParallelFor::ParallelFor(int threads) : threads_(threads) {
    if (threads < 1) {
        throw RaptorError("ParallelFor: threads = " + std::to_string(threads) + ", expected >= 1");
    }
    for (int w = 1; w < threads; w++) {
        pool_.emplace_back([this, w] { work(w); });
    }
}

ParallelFor::~ParallelFor() {
    {
        std::lock_guard<std::mutex> lock(mutex_);
        stop_ = true;
    }
    start_.notify_all();
    for (auto& thread : pool_) {
        thread.join();
    }
}

void ParallelFor::take_indices(int worker) {
    while (true) {
        int index;
        {
            std::lock_guard<std::mutex> lock(mutex_);
            if (next_ >= count_) {
                return;
            }
            index = next_++;
        }
        invoke_(context_, index, worker);
        std::lock_guard<std::mutex> lock(mutex_);
        finished_++;
        if (finished_ == count_) {
            done_.notify_all();
        }
    }
}

void ParallelFor::work(int worker) {
    int seen = 0;
    while (true) {
        {
            std::unique_lock<std::mutex> lock(mutex_);
            start_.wait(lock, [&] { return stop_ || generation_ != seen; });
            if (stop_) {
                return;
            }
            seen = generation_;
            busy_++;
        }
        take_indices(worker);
        std::lock_guard<std::mutex> lock(mutex_);
        busy_--;
        done_.notify_all();
    }
}

void ParallelFor::run_erased(int count, Invoke invoke, void* context) {
    if (threads_ == 1 || count <= 1) {
        for (int i = 0; i < count; i++) {
            invoke(context, i, 0);
        }
        return;
    }
    {
        std::lock_guard<std::mutex> lock(mutex_);
        invoke_ = invoke;
        context_ = context;
        count_ = count;
        next_ = 0;
        finished_ = 0;
        generation_++;
    }
    start_.notify_all();
    take_indices(0);
    std::unique_lock<std::mutex> lock(mutex_);
    // Wait until every index is done and no worker still holds a reference to body.
    done_.wait(lock, [&] { return finished_ == count_ && busy_ == 0; });
    invoke_ = nullptr;
    context_ = nullptr;
}

}  // namespace RAPTOR
