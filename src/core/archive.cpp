#include "core/archive.h"

#include <mutex>
#include <set>

namespace gs {

const char* internString(const std::string& s) {
  // Node-based: an element's c_str() stays where it is while others are added. Sweeps load
  // checkpoints from several threads, hence the lock.
  static std::mutex mu;
  static std::set<std::string> strings;
  std::lock_guard<std::mutex> lk(mu);
  return strings.insert(s).first->c_str();
}

}  // namespace gs
