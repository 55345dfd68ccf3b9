#pragma once
// Exact nearest neighbours in the arm's joint space by a flat scan over coordinates kept beside the elements.

#include <cstddef>
#include <limits>
#include <vector>

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/datastructures/NearestNeighborsLinear.h>
#include <ompl/util/Exception.h>

#include "puma_blocks/common/types.h"

namespace puma_blocks {

namespace nearest_detail {
/// Elements a block of JointNearestNeighbors' coordinates holds.
constexpr std::size_t kBlock = 8;
/// The index of the element nearest q among `blocks` blocks (coordinate j of element i at
/// [(i / kBlock) * kDof * kBlock + j * kBlock + i % kBlock]; an unused lane +infinity): the smallest index of those
/// at the least squared distance, summed in joint order as RealVectorStateSpace::distance sums. AVX2 where the
/// CPU has it; nearestInBlocksPlain gives the same index on any.
std::size_t nearestInBlocks(const double* coordinates, std::size_t blocks, const double* q);
std::size_t nearestInBlocksPlain(const double* coordinates, std::size_t blocks, const double* q);
}  // namespace nearest_detail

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
  static constexpr std::size_t kBlock = nearest_detail::kBlock;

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
    return this->data_[nearest_detail::nearestInBlocks(coordinates_.data(), (n + kBlock - 1) / kBlock, values(data))];
  }

 private:
  static const double* values(const T& x) {
    return x->state->template as<ompl::base::RealVectorStateSpace::StateType>()->values;
  }

  // Element i (the next after those placed) has its coordinate j at [(i / kBlock) * kDof * kBlock + j * kBlock +
  // i % kBlock]. A new block starts at +infinity: its unused lanes are infinitely far and never nearest.
  void place(const T& x, std::size_t i) {
    if (i % kBlock == 0)
      coordinates_.resize(coordinates_.size() + kDof * kBlock, std::numeric_limits<double>::infinity());
    double* block = coordinates_.data() + (i / kBlock) * kDof * kBlock;
    const double* v = values(x);
    for (std::size_t j = 0; j < kDof; ++j) block[j * kBlock + i % kBlock] = v[j];
  }

  std::vector<double> coordinates_;
};

}  // namespace puma_blocks
