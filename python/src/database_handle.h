#pragma once
/// The Python Database object: a partsynth::Database with a mutex, because a Database is not
/// thread-safe and the module releases the GIL during long calls (two Python threads may then
/// reach the same object).
#include <memory>
#include <mutex>

#include <pybind11/pybind11.h>

#include "partsynth/store/database.h"

namespace partsynth::python {

struct DatabaseHandle {
  explicit DatabaseHandle(Database database) : db(std::move(database)) {}
  Database db;
  std::mutex mutex;
};

using DatabasePtr = std::shared_ptr<DatabaseHandle>;

/// Locks a DatabaseHandle from a thread that holds the GIL, releasing the GIL while it waits (the
/// worker of a long call holds the lock and may need the GIL for a progress callback).
class DbLock {
 public:
  explicit DbLock(DatabaseHandle& h) : h_(h) {
    pybind11::gil_scoped_release release;
    h_.mutex.lock();
  }
  ~DbLock() { h_.mutex.unlock(); }
  DbLock(const DbLock&) = delete;
  DbLock& operator=(const DbLock&) = delete;

 private:
  DatabaseHandle& h_;
};

/// Bindings of the areas, one file each (module.cpp calls them in this order).
void bind_collection(pybind11::module_& m);
void bind_coanalysis(pybind11::module_& m);
void bind_analysis(pybind11::module_& m);
void bind_session(pybind11::module_& m);
void bind_shape_tasks(pybind11::module_& m);

}  // namespace partsynth::python
