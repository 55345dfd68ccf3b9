#pragma once
// Exact nearest neighbours in the arm's joint space by a flat scan over coordinates kept beside the elements.

#include <algorithm>
#include <cstddef>
#include <limits>
#include <vector>

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/datastructures/NearestNeighborsLinear.h>
#include <ompl/util/Exception.h>

#include "puma_blocks/common/types.h"

namespace puma_blocks {

/// \brief OMPL's linear nearest-neighbour structure with a fast nearest(): the elements' joint coordinates are
/// copied, as they are added, into blocks of kBlock elements a coordinate, and a query scans them with the
/// arithmetic RealVectorStateSpace::distance does (differences squared and summed in joint order), so each
/// element's squared distance is the square of the distance the planner's distance function gives, before its
/// square root.
///
/// RRTConnect's trees hold tens to a few hundred motions. Over those OMPL's GNAT took about 2,000 instructions a
/// query, most of them calls through the std::function distance and the virtual StateSpace::distance; the scan
/// takes a few hundred (benchmarks/README.md, "Planning one motion").
///
/// T is a pointer to a planner's motion with a `state` member holding a RealVectorStateSpace state of kDof
/// dimensions, and the distance function set on the structure is the space's Euclidean distance (the planners'
/// own, si->distance, on the joint space). nearestK() and nearestR() are NearestNeighborsLinear's, through the
/// distance function. Ties go to the element added first; a planner's samples are continuous, so exact ties
/// between distinct states do not arise in practice.
template <typename T>
class JointNearestNeighbors : public ompl::NearestNeighborsLinear<T> {
  using Base = ompl::NearestNeighborsLinear<T>;

 public:
  static constexpr std::size_t kBlock = 8;

  void clear() override {
    Base::clear();
    coordinates_.clear();
  }

  void add(const T& data) override {
    Base::add(data);
    place(data, this->data_.size() - 1);
  }

  void add(const std::vector<T>& data) override {
    for (const T& d : data) add(d);
  }

  bool remove(const T& data) override {
    if (!Base::remove(data)) return false;
    coordinates_.clear();
    for (std::size_t i = 0; i < this->data_.size(); ++i) place(this->data_[i], i);
    return true;
  }

  T nearest(const T& data) const override {
    const std::size_t n = this->data_.size();
    if (n == 0) throw ompl::Exception("No elements found in nearest neighbors data structure");
    const double* q = values(data);
    double best = std::numeric_limits<double>::infinity();
    std::size_t at = 0;
    for (std::size_t begin = 0; begin < n; begin += kBlock) {
      const double* block = coordinates_.data() + begin * kDof;
      double d2[kBlock] = {};
      // The lanes of a block are independent: this loop is vectorised, each lane's sum in joint order.
      for (std::size_t j = 0; j < kDof; ++j)
        for (std::size_t l = 0; l < kBlock; ++l) {
          const double diff = block[j * kBlock + l] - q[j];
          d2[l] += diff * diff;
        }
      const std::size_t lanes = std::min(kBlock, n - begin);
      for (std::size_t l = 0; l < lanes; ++l)
        if (d2[l] < best) {
          best = d2[l];
          at = begin + l;
        }
    }
    return this->data_[at];
  }

 private:
  static const double* values(const T& x) {
    return x->state->template as<ompl::base::RealVectorStateSpace::StateType>()->values;
  }

  // Element i (the next after those placed) has its coordinate j at [(i / kBlock) * kDof * kBlock + j * kBlock + i % kBlock]; a new block starts
  // zeroed (its unused lanes are computed and never read).
  void place(const T& x, std::size_t i) {
    if (i % kBlock == 0) coordinates_.resize(coordinates_.size() + kDof * kBlock, 0.0);
    double* block = coordinates_.data() + (i / kBlock) * kDof * kBlock;
    const double* v = values(x);
    for (std::size_t j = 0; j < kDof; ++j) block[j * kBlock + i % kBlock] = v[j];
  }

  std::vector<double> coordinates_;
};

}  // namespace puma_blocks
