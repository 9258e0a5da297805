#include "view/live_feed.hpp"

namespace ppfc::app {

void LiveFeed::offer(const std::vector<TraceRow>& trace, const std::vector<DepositPoint>& deposit) {
  if (closed_) return;
  std::unique_lock<std::mutex> lock(mutex_, std::try_to_lock);
  if (lock.owns_lock()) hand_over(trace, deposit);
}

void LiveFeed::finish(const std::vector<TraceRow>& trace, const std::vector<DepositPoint>& deposit,
                      const std::string& outcome) {
  const std::lock_guard<std::mutex> lock(mutex_);
  if (!closed_) hand_over(trace, deposit);
  pending_.finished = true;
  pending_.outcome = outcome;
}

LiveBatch LiveFeed::take() {
  LiveBatch batch;
  const std::lock_guard<std::mutex> lock(mutex_);
  std::swap(batch, pending_);
  // the end stays known to every later take
  pending_.finished = batch.finished;
  pending_.outcome = batch.outcome;
  return batch;
}

// with the slot held: the rows and points after those handed over
void LiveFeed::hand_over(const std::vector<TraceRow>& trace,
                         const std::vector<DepositPoint>& deposit) {
  if (trace.size() > rows_sent_) {
    pending_.rows.insert(pending_.rows.end(), trace.begin() + rows_sent_, trace.end());
  }
  if (deposit.size() > points_sent_) {
    pending_.points.insert(pending_.points.end(), deposit.begin() + points_sent_, deposit.end());
  }
  rows_sent_ = trace.size();
  points_sent_ = deposit.size();
}

}  // namespace ppfc::app
