#include "lockstep_resend.hpp"

#include <algorithm>
#include <mutex>
#include <vector>

namespace tandem::io {

namespace {
// Parallel sweeps build and run diagrams on several threads.
std::mutex& senders_mutex() {
  static std::mutex mutex;
  return mutex;
}
std::vector<const Resender*>& senders() {
  static std::vector<const Resender*> list;
  return list;
}
}  // namespace

void add_lockstep_sender(const Resender* sender) {
  const std::lock_guard lock(senders_mutex());
  senders().push_back(sender);
}

void remove_lockstep_sender(const Resender* sender) {
  const std::lock_guard lock(senders_mutex());
  auto& list = senders();
  list.erase(std::remove(list.begin(), list.end(), sender), list.end());
}

void resend_lockstep_packets() {
  const std::lock_guard lock(senders_mutex());
  for (const Resender* sender : senders()) sender->resend();
}

}  // namespace tandem::io
