#pragma once
/// A collection read one shape at a time, so a writer holds one shape in memory instead of the
/// whole collection (`import` of 10,000 sample chairs: about 0.9 GB of meshes at once otherwise).
#include <cstddef>
#include <string>

#include "partsynth/core/collection.h"
#include "partsynth/core/label_set.h"
#include "partsynth/core/shape.h"

namespace partsynth {

class ShapeStream {
 public:
  virtual ~ShapeStream() = default;
  /// The next shape, or nullptr after the last; valid until the next call. Its label indices
  /// refer to labels() as it is after this call.
  virtual const Shape* next() = 0;
  /// The labels of the shapes read so far. It only grows by appending, so a label index keeps
  /// its meaning for the rest of the stream.
  virtual const LabelSet& labels() const = 0;
  /// The collection's family (may be empty).
  virtual const std::string& family() const = 0;
  /// How many shapes the stream yields in all (for progress).
  virtual size_t size() const = 0;
};

/// The shapes of a Collection in memory, in order (labels: the collection's, all from the start).
class CollectionStream final : public ShapeStream {
 public:
  explicit CollectionStream(const Collection& collection) : c_(collection) {}
  const Shape* next() override { return next_ < c_.shapes.size() ? &c_.shapes[next_++] : nullptr; }
  const LabelSet& labels() const override { return c_.labels; }
  const std::string& family() const override { return c_.family; }
  size_t size() const override { return c_.shapes.size(); }

 private:
  const Collection& c_;
  size_t next_ = 0;
};

}  // namespace partsynth
