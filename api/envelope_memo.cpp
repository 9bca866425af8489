#include "api/envelope_memo.hpp"

namespace rollres::api::envelope {

EvaluationMemo& EvaluationMemo::instance() {
  static EvaluationMemo memo;
  return memo;
}

nlohmann::json EvaluationMemo::get(const std::string& key, const std::function<nlohmann::json()>& compute,
                                   const std::function<bool(const nlohmann::json&)>& keep) {
  for (;;) {
    std::promise<Entry> promise;
    std::shared_future<Entry> found;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      const auto it = table_.find(key);
      if (it != table_.end()) {
        found = it->second;
      } else {
        table_.emplace(key, promise.get_future().share());
        order_.push_back(key);
        while (order_.size() > kCapacity) {  // the oldest go first; a waiter keeps its future
          table_.erase(order_.front());
          order_.pop_front();
        }
      }
    }
    if (found.valid()) {
      const Entry& e = found.get();  // rethrows the computing thread's exception
      if (e.kept) {
        reused_.fetch_add(1);
        return e.value;
      }
      continue;  // not kept (cancelled there): compute it here
    }
    Entry e;
    try {
      e.value = compute();
      e.kept = keep(e.value);
    } catch (...) {
      {
        std::lock_guard<std::mutex> lock(mutex_);
        table_.erase(key);
      }
      promise.set_exception(std::current_exception());
      throw;
    }
    computed_.fetch_add(1);
    if (!e.kept) {
      std::lock_guard<std::mutex> lock(mutex_);
      table_.erase(key);
    }
    promise.set_value(e);
    return e.value;
  }
}

std::size_t EvaluationMemo::size() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return table_.size();
}

void EvaluationMemo::clear() {
  std::lock_guard<std::mutex> lock(mutex_);
  table_.clear();
  order_.clear();
}

}  // namespace rollres::api::envelope
