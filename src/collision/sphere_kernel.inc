// The SphereChecker's kernel, written once against an `Ops` type (a float vector F of Ops::kLanes lanes and its
// mask M) and included twice by sphere_checker.cpp: once for plain floats (one lane) and once inside a region
// compiled for AVX2 (eight lanes). Every lane goes through the same IEEE operations in the same order (products
// and sums only, never fused: neither compilation has FMA enabled), and no lane's answer depends on another's:
// each level of the hierarchy (cluster box, bounding sphere, bounding box, sphere group, spheres) is ANDed into
// the answer, and the skips only skip work that cannot change an undecided lane. So both kernels give
// identical answers.
// No include guard: meant to be included more than once, inside a namespace that defines `Ops`. The small
// helpers are forced inline (KERNEL_INLINE): with four instances of the kernel GCC 12 stopped inlining `near` and
// `transform`, which cost seed-5's solve 8 million instructions in calls.

using F = Ops::F;
using M = Ops::M;
constexpr std::size_t W = Ops::kLanes;

// sin and cos of W angles: reduction by pi/2 in double (Ops::reduce), then cephes' single-precision
// polynomials on [-pi/4, pi/4] (absolute error about 1e-7).
KERNEL_INLINE void sinCos(const double* q, F& s, F& c) {
  F r;
  M swap, neg_s, neg_c;
  Ops::reduce(q, r, swap, neg_s, neg_c);
  const F r2 = Ops::mul(r, r);
  F ps = Ops::add(Ops::set(8.3321608736e-3f), Ops::mul(r2, Ops::set(-1.9515295891e-4f)));
  ps = Ops::add(Ops::set(-1.6666654611e-1f), Ops::mul(r2, ps));
  ps = Ops::add(r, Ops::mul(Ops::mul(r, r2), ps));
  F pc = Ops::add(Ops::set(-1.388731625493765e-3f), Ops::mul(r2, Ops::set(2.443315711809948e-5f)));
  pc = Ops::add(Ops::set(4.166664568298827e-2f), Ops::mul(r2, pc));
  pc = Ops::add(Ops::sub(Ops::set(1.0f), Ops::mul(Ops::set(0.5f), r2)), Ops::mul(Ops::mul(r2, r2), pc));
  s = Ops::select(swap, pc, ps);
  c = Ops::select(swap, ps, pc);
  s = Ops::select(neg_s, Ops::neg(s), s);
  c = Ops::select(neg_c, Ops::neg(c), c);
}

struct Frame {
  F r[9];  // rotation, row major
  F t[3];
};

// p = frame * local (local a constant point).
KERNEL_INLINE void transform(const Frame& f, const float* local, F* p) {
  const F x = Ops::set(local[0]), y = Ops::set(local[1]), z = Ops::set(local[2]);
  for (int i = 0; i < 3; ++i)
    p[i] = Ops::add(f.t[i], Ops::add(Ops::add(Ops::mul(f.r[3 * i], x), Ops::mul(f.r[3 * i + 1], y)),
                                     Ops::mul(f.r[3 * i + 2], z)));
}

// Whether a point comes within `reach` of a world object (exact distance to a box or an upright cylinder; with
// `as_box`, to the cylinder's bounding box: a superset).
KERNEL_INLINE M near(const F* p, const SphereObject& o, float reach, bool as_box = false) {
  const F dx = Ops::sub(p[0], Ops::set(o.centre[0]));
  const F dy = Ops::sub(p[1], Ops::set(o.centre[1]));
  const F dz = Ops::sub(p[2], Ops::set(o.centre[2]));
  const F zero = Ops::set(0.0f);
  const F ez = Ops::max(Ops::sub(Ops::abs(dz), Ops::set(o.half[2])), zero);
  F d2;
  if (o.cylinder && !as_box) {
    const F radial = Ops::max(Ops::sub(Ops::sqrt(Ops::add(Ops::mul(dx, dx), Ops::mul(dy, dy))), Ops::set(o.half[0])), zero);
    d2 = Ops::add(Ops::mul(radial, radial), Ops::mul(ez, ez));
  } else {
    const F ex = Ops::max(Ops::sub(Ops::abs(dx), Ops::set(o.half[0])), zero);
    const F ey = Ops::max(Ops::sub(Ops::abs(dy), Ops::set(o.half[1])), zero);
    d2 = Ops::add(Ops::add(Ops::mul(ex, ex), Ops::mul(ey, ey)), Ops::mul(ez, ez));
  }
  const float r = reach + o.rounding;
  return Ops::le(d2, Ops::set(r * r));
}

// The rotation of shape s's own frame (columns: its axes in the world): its link frame's own where the shape is
// not turned in it (no copy), else computed into `buffer`.
KERNEL_INLINE const F* shapeRotation(const Frame& f, const SphereShape& s, F* buffer) {
  if (!s.turned) return f.r;
  for (int r = 0; r < 3; ++r)
    for (int k = 0; k < 3; ++k)
      buffer[3 * r + k] = Ops::add(Ops::add(Ops::mul(f.r[3 * r], Ops::set(s.rotation[k])),
                                            Ops::mul(f.r[3 * r + 1], Ops::set(s.rotation[3 + k]))),
                                   Ops::mul(f.r[3 * r + 2], Ops::set(s.rotation[6 + k])));
  return buffer;
}

// Half edges of the world-axis box around shape s (its primitive's box turned by its pose), and that pose's
// rotation (its axes' columns; see shapeRotation).
KERNEL_INLINE const F* shapeExtent(const Frame& f, const SphereShape& s, F* extent, F* buffer) {
  const F* rot = shapeRotation(f, s, buffer);
  const float* h = s.box_half;
  for (int r = 0; r < 3; ++r)
    extent[r] = Ops::add(Ops::add(Ops::mul(Ops::abs(rot[3 * r]), Ops::set(h[0])), Ops::mul(Ops::abs(rot[3 * r + 1]), Ops::set(h[1]))),
                         Ops::mul(Ops::abs(rot[3 * r + 2]), Ops::set(h[2])));
  return rot;
}

// Whether the object's box, grown by its padding, reaches the shape's own (turned) box along each of that box's
// axes: the separating-axis test on the three normals the world-axis test (boxesNear) leaves out, which is what
// tells a long link lying diagonally beside the wall from one touching it.
KERNEL_INLINE M turnedBoxNear(const F* c, const F* rot, const SphereShape& s, const SphereObject& o, float padding) {
  const F d[3] = {Ops::sub(c[0], Ops::set(o.centre[0])), Ops::sub(c[1], Ops::set(o.centre[1])),
                  Ops::sub(c[2], Ops::set(o.centre[2]))};
  M near = Ops::all_lanes();
  for (int k = 0; k < 3; ++k) {
    const F local = Ops::add(Ops::add(Ops::mul(rot[k], d[0]), Ops::mul(rot[3 + k], d[1])), Ops::mul(rot[6 + k], d[2]));
    const F spread = Ops::add(Ops::add(Ops::mul(Ops::abs(rot[k]), Ops::set(o.half[0])), Ops::mul(Ops::abs(rot[3 + k]), Ops::set(o.half[1]))),
                              Ops::mul(Ops::abs(rot[6 + k]), Ops::set(o.half[2])));
    const F gap = Ops::sub(Ops::sub(Ops::abs(local), Ops::set(s.box_half[k])), spread);
    near = Ops::both(near, Ops::le(gap, Ops::set(padding)));
  }
  return near;
}

// Whether the box about `c` with half edges `extent` comes within `padding` (the object's) of its bounding box.
KERNEL_INLINE M boxesNear(const F* c, const F* extent, const SphereObject& o, float padding) {
  const F zero = Ops::set(0.0f);
  F d2 = zero;
  for (int k = 0; k < 3; ++k) {
    const F gap = Ops::max(Ops::sub(Ops::sub(Ops::abs(Ops::sub(c[k], Ops::set(o.centre[k]))), extent[k]), Ops::set(o.half[k])), zero);
    d2 = Ops::add(d2, Ops::mul(gap, gap));
  }
  return Ops::le(d2, Ops::set(padding * padding));
}

// Whether two shapes' boxes come within `padding` of each other along each of their six face normals (the
// separating-axis test without the edge axes): a superset of the pairs that touch, much tighter than their
// bounding spheres for the long and flat shapes (the pedestal, the forearm, the gripper).
KERNEL_INLINE M boxesMeet(const F* ca, const F* ra, const float* ha, const F* cb, const F* rb, const float* hb, float padding) {
  F rel[9], spread[9], d[3];
  const F w[3] = {Ops::sub(cb[0], ca[0]), Ops::sub(cb[1], ca[1]), Ops::sub(cb[2], ca[2])};
  for (int i = 0; i < 3; ++i) {
    d[i] = Ops::add(Ops::add(Ops::mul(ra[i], w[0]), Ops::mul(ra[3 + i], w[1])), Ops::mul(ra[6 + i], w[2]));
    for (int j = 0; j < 3; ++j) {
      rel[3 * i + j] = Ops::add(Ops::add(Ops::mul(ra[i], rb[j]), Ops::mul(ra[3 + i], rb[3 + j])), Ops::mul(ra[6 + i], rb[6 + j]));
      spread[3 * i + j] = Ops::abs(rel[3 * i + j]);
    }
  }
  const F pad = Ops::set(padding);
  M meet = Ops::all_lanes();
  for (int i = 0; i < 3; ++i) {  // a's normals
    const F reach = Ops::add(Ops::add(Ops::add(Ops::set(ha[i]), Ops::mul(spread[3 * i], Ops::set(hb[0]))),
                                      Ops::mul(spread[3 * i + 1], Ops::set(hb[1]))), Ops::mul(spread[3 * i + 2], Ops::set(hb[2])));
    meet = Ops::both(meet, Ops::le(Ops::sub(Ops::abs(d[i]), reach), pad));
  }
  for (int j = 0; j < 3; ++j) {  // b's normals
    const F along = Ops::add(Ops::add(Ops::mul(rel[j], d[0]), Ops::mul(rel[3 + j], d[1])), Ops::mul(rel[6 + j], d[2]));
    const F reach = Ops::add(Ops::add(Ops::add(Ops::set(hb[j]), Ops::mul(spread[j], Ops::set(ha[0]))),
                                      Ops::mul(spread[3 + j], Ops::set(ha[1]))), Ops::mul(spread[6 + j], Ops::set(ha[2])));
    meet = Ops::both(meet, Ops::le(Ops::sub(Ops::abs(along), reach), pad));
  }
  return meet;
}

KERNEL_INLINE M within(const F* a, const F* b, float reach) {
  const F dx = Ops::sub(a[0], b[0]), dy = Ops::sub(a[1], b[1]), dz = Ops::sub(a[2], b[2]);
  const F d2 = Ops::add(Ops::add(Ops::mul(dx, dx), Ops::mul(dy, dy)), Ops::mul(dz, dz));
  return Ops::le(d2, Ops::set(reach * reach));
}

// The centres of group g's spheres of shape s, into out[sphere - s.sphere_begin].
KERNEL_INLINE void groupCentres(const SphereModel& m, const Frame* frames, const SphereShape& s, const SphereGroup& g,
                         F (*out)[3]) {
  const Frame& f = frames[s.frame];
  for (std::uint32_t i = g.begin; i < g.end; ++i) transform(f, m.spheres[i].centre, out[i - s.sphere_begin]);
}

// Whether one of shape s's inner spheres (centre c, axes rot) reaches kCertainDepth into object o grown by its
// padding: then the shape itself does, and the exact checker finds the contact.
KERNEL_INLINE M innerDeep(const F* c, const F* rot, const SphereShape& s, const SphereObject& o) {
  const float reach =
      s.inner_radius + o.padding - static_cast<float>(SphereChecker::kMargin + SphereChecker::kCertainDepth);
  if (reach <= 0.0f) return Ops::none();
  M deep = near(c, o, reach);
  if (s.inner_offset == 0.0f) return deep;
  const int a = s.inner_axis;
  for (const float along : {s.inner_offset, -s.inner_offset}) {
    const F t = Ops::set(along);
    const F p[3] = {Ops::add(c[0], Ops::mul(rot[a], t)), Ops::add(c[1], Ops::mul(rot[3 + a], t)),
                    Ops::add(c[2], Ops::mul(rot[6 + a], t))};
    deep = Ops::either(deep, near(p, o, reach));
  }
  return deep;
}

// Forward kinematics of the frames the shapes hang from, W configurations at once, and the shapes' centres.
KERNEL_INLINE void placeShapes(const SphereModel& m, const double (*q)[W], Frame* frames, F (*centre)[3]) {
  F sq[kDof], cq[kDof];
  for (std::size_t j = 0; j < kDof; ++j) sinCos(q[j], sq[j], cq[j]);
  for (std::size_t i = 0; i < m.links.size(); ++i) {
    const SphereLink& l = m.links[i];
    Frame& f = frames[i];
    if (l.parent < 0) {
      for (int k = 0; k < 9; ++k) f.r[k] = Ops::set(l.rotation[k]);
      for (int k = 0; k < 3; ++k) f.t[k] = Ops::set(l.translation[k]);
    } else {
      const Frame& p = frames[l.parent];
      transform(p, l.translation, f.t);
      if (l.permutation) {
        for (int c = 0; c < 3; ++c) {  // column c is +/- the parent's column perm_axis[c]
          const F* from = p.r + l.perm_axis[c];
          if (l.perm_negate[c])
            for (int r = 0; r < 3; ++r) f.r[3 * r + c] = Ops::neg(from[3 * r]);
          else
            for (int r = 0; r < 3; ++r) f.r[3 * r + c] = from[3 * r];
        }
      } else {
        for (int r = 0; r < 3; ++r)
          for (int c = 0; c < 3; ++c)
            f.r[3 * r + c] = Ops::add(Ops::add(Ops::mul(p.r[3 * r], Ops::set(l.rotation[c])),
                                               Ops::mul(p.r[3 * r + 1], Ops::set(l.rotation[3 + c]))),
                                      Ops::mul(p.r[3 * r + 2], Ops::set(l.rotation[6 + c])));
      }
    }
    if (l.joint < 0) continue;
    const F s = sq[l.joint], c = cq[l.joint];
    if (l.z_axis) {  // R * Rz(q): columns 0 and 1 turn
      for (int r = 0; r < 3; ++r) {
        const F x = f.r[3 * r], y = f.r[3 * r + 1];
        f.r[3 * r] = Ops::add(Ops::mul(c, x), Ops::mul(s, y));
        f.r[3 * r + 1] = Ops::sub(Ops::mul(c, y), Ops::mul(s, x));
      }
    } else {  // R * (A + cos B + sin C), Rodrigues' formula
      F rot[9];
      for (int k = 0; k < 9; ++k)
        rot[k] = Ops::add(Ops::add(Ops::set(l.axis_a[k]), Ops::mul(c, Ops::set(l.axis_b[k]))),
                          Ops::mul(s, Ops::set(l.axis_c[k])));
      F out[9];
      for (int r = 0; r < 3; ++r)
        for (int k = 0; k < 3; ++k)
          out[3 * r + k] = Ops::add(Ops::add(Ops::mul(f.r[3 * r], rot[k]), Ops::mul(f.r[3 * r + 1], rot[3 + k])),
                                    Ops::mul(f.r[3 * r + 2], rot[6 + k]));
      for (int k = 0; k < 9; ++k) f.r[k] = out[k];
    }
  }
  for (std::size_t i = 0; i < m.shapes.size(); ++i) transform(frames[m.shapes[i].frame], m.shapes[i].centre, centre[i]);
}

// The answers for W configurations: bit l of the result set when configuration l collides (spheres). With
// kStopAtAny it returns as soon as some lane is found colliding: the lanes set then collide, the others are
// undecided. A search for a colliding state needs no more, and most batches it sends collide. With kCertain
// (and kStopAtAny) it goes on until some lane is certain, where a shape's inner spheres reach deep into a world
// object (innerDeep), or the world is done; `certain` gets those lanes.
//
// With kGrown, each shape's tests against the world are grown by grow->shape[i] and each self pair's by
// grow->pair[k], and a pair with a joint-angle table counts as apart only where every cell within grow->angle[k]
// of its angle is (SphereChecker::coverBatch).
template <bool kStopAtAny = false, bool kCertain = false, bool kGrown = false>
inline M collides(const SphereModel& m, const double (*q)[W], M* certain = nullptr, const Growth* grow = nullptr) {
  // kCertain without kStopAtAny: every lane's certain contacts with the world (certainBatch); the lanes hit are
  // then those of the world only.
  static_assert(!(kGrown && kCertain), "a grown model's contacts are not certain");
  Frame frames[RobotModel::kMaxLinks];
  F centre[checker_detail::kMaxMovingShapes][3];
  placeShapes(m, q, frames, centre);

  F a[collision_detail::kMaxSpheresPerShape][3];
  M hit = Ops::none();
  // Lanes no further test can change: those hit, or with kCertain those certain (`sure`), since a lane hit
  // where the contact is shallow may still reach deep into another object.
  M sure = Ops::none();
  M& done = kCertain ? sure : hit;
  // The shapes against the world, in SphereModel::world_order.
  for (const std::uint8_t i : m.world_order) {
    const SphereShape& s = m.shapes[i];
    if (s.world_begin == s.world_end) continue;
    const float gw = kGrown ? grow->shape[i] : 0.0f;
    const M cluster = s.has_cluster ? near(centre[i], s.cluster, kGrown ? s.bound + gw : s.bound) : Ops::none();
    const bool grouped = s.group_end - s.group_begin > 1;
    bool boxed = false;
    F extent[3], rot_buffer[9];
    const F* rot = nullptr;
    std::uint32_t placed = 0, group_placed = 0;  // bit g: group g's sphere centres, its own centre computed
    F group_centre[collision_detail::kMaxSpheresPerShape][3];
    for (std::uint32_t k = s.world_begin; k < s.world_end; ++k) {
      const SphereObject& o = m.objects[m.world[k]];
      // The blocks come last, and the lanes done only grow: where the cluster leaves none, no block can.
      if (o.clustered && !Ops::any(Ops::butNot(cluster, done))) break;
      const float pad = kGrown ? o.padding + gw : o.padding;
      // The bounding sphere against the object's bounding box (a cylinder's too: no square root here).
      M bound = near(centre[i], o, s.bound + pad, true);
      if (o.clustered) bound = Ops::both(bound, cluster);
      if (!Ops::any(Ops::butNot(bound, done))) continue;
      // The shape's own box (turned), through its world bounding box, against the object's box: much tighter
      // than the bounding sphere for the long links.
      if (!boxed) {
        rot = shapeExtent(frames[s.frame], s, extent, rot_buffer);
        boxed = true;
      }
      bound = Ops::both(bound, boxesNear(centre[i], extent, o, pad));
      if (!Ops::any(Ops::butNot(bound, done))) continue;
      bound = Ops::both(bound, turnedBoxNear(centre[i], rot, s, o, pad));
      if (!Ops::any(Ops::butNot(bound, done))) continue;
      M spheres = Ops::none();
      for (std::uint32_t gi = s.group_begin; gi < s.group_end; ++gi) {
        const SphereGroup& g = m.groups[gi];
        const std::uint32_t bit = std::uint32_t{1} << (gi - s.group_begin);
        M gate = bound;
        if (grouped) {
          if (!(group_placed & bit)) transform(frames[s.frame], g.centre, group_centre[gi - s.group_begin]);
          group_placed |= bit;
          gate = Ops::both(bound, near(group_centre[gi - s.group_begin], o, g.radius + pad, true));
          if (!Ops::any(Ops::butNot(gate, done))) continue;
        }
        if (!(placed & bit)) groupCentres(m, frames, s, g, a);
        placed |= bit;
        M touch = Ops::none();
        for (std::uint32_t n = g.begin; n < g.end; ++n)
          touch = Ops::either(touch, near(a[n - s.sphere_begin], o, m.spheres[n].radius + pad));
        spheres = Ops::either(spheres, Ops::both(gate, touch));
      }
      hit = Ops::either(hit, spheres);
      if (kCertain && Ops::any(spheres)) sure = Ops::either(sure, Ops::both(spheres, innerDeep(centre[i], rot, s, o)));
      if (kStopAtAny ? Ops::any(done) : Ops::all(done)) {
        if (kCertain) *certain = sure;
        return hit;
      }
    }
  }
  if (kCertain) {
    *certain = sure;
    // Self contacts are never certain: the lanes hit are a search's answer, and nothing is left to a batch's.
    if (!kStopAtAny || Ops::any(hit)) return hit;
  }
  // The self pairs: one shape's spheres, moved into the other's frame, against it; where they touch, the other
  // shape's spheres against the first. Each test holds every real contact, so both must report one.
  // `boxes`: where the bounding sphere does not rule a lane out, the two shapes' boxes are tested before the
  // spheres (on the first side only: the second runs on the lanes where the first found spheres touching).
  const auto side = [&](std::size_t spheres_of, std::size_t exact, float padding, M gate, bool boxes) -> M {
    const SphereShape& ss = m.shapes[spheres_of];
    const SphereShape& se = m.shapes[exact];
    F rot_buffer[9];
    const F* rot = shapeRotation(frames[se.frame], se, rot_buffer);  // the exact shape's axes in the world
    const F* ce = centre[exact];
    const auto local = [&](const F* x, F* out) {
      const F d[3] = {Ops::sub(x[0], ce[0]), Ops::sub(x[1], ce[1]), Ops::sub(x[2], ce[2])};
      for (int k = 0; k < 3; ++k)
        out[k] = Ops::add(Ops::add(Ops::mul(rot[k], d[0]), Ops::mul(rot[3 + k], d[1])), Ops::mul(rot[6 + k], d[2]));
    };
    // The bounding sphere against the exact shape's box (the pedestal is too long for a bounding sphere).
    F lc[3];
    local(centre[spheres_of], lc);
    M close = Ops::both(gate, near(lc, se.exact, ss.bound + padding, true));
    if (!Ops::any(Ops::butNot(close, hit))) return Ops::none();
    if (boxes) {
      F rs_buffer[9];
      const F* rs = shapeRotation(frames[ss.frame], ss, rs_buffer);
      close = Ops::both(close, boxesMeet(centre[exact], rot, se.box_half, centre[spheres_of], rs, ss.box_half, padding));
      if (!Ops::any(Ops::butNot(close, hit))) return Ops::none();
    }
    const bool grouped = ss.group_end - ss.group_begin > 1;
    M touch = Ops::none();
    for (std::uint32_t gi = ss.group_begin; gi < ss.group_end; ++gi) {
      const SphereGroup& g = m.groups[gi];
      M gate = close;
      if (grouped) {
        F gw[3], gl[3];
        transform(frames[ss.frame], g.centre, gw);
        local(gw, gl);
        gate = Ops::both(close, near(gl, se.exact, g.radius + padding, true));
        if (!Ops::any(Ops::butNot(gate, hit))) continue;
      }
      groupCentres(m, frames, ss, g, a);
      M t = Ops::none();
      for (std::uint32_t i = g.begin; i < g.end; ++i) {
        F li[3];
        local(a[i - ss.sphere_begin], li);
        t = Ops::either(t, near(li, se.exact, m.spheres[i].radius + padding));
      }
      touch = Ops::either(touch, Ops::both(gate, t));
    }
    return touch;
  };
  for (std::size_t k = 0; k < m.self.size(); ++k) {
    const SelfPair& p = m.self[k];
    const float pad = kGrown ? p.padding + grow->pair[k] : p.padding;
    M bound = within(centre[p.spheres], centre[p.exact], m.shapes[p.spheres].bound + m.shapes[p.exact].bound + pad);
    if (p.apart)
      bound = Ops::butNot(bound, Ops::fromBits(kGrown ? apartOverLanes(p, q[p.joint], grow->angle[k], W)
                                                      : apartLanes(p, q[p.joint], W)));
    if (!Ops::any(Ops::butNot(bound, hit))) continue;

    const M first = side(p.spheres, p.exact, pad, bound, true);
    if (!Ops::any(Ops::butNot(first, hit))) continue;
    hit = Ops::either(hit, side(p.exact, p.spheres, pad, first, false));
    if (kStopAtAny ? Ops::any(hit) : Ops::all(hit)) return hit;
  }
  return hit;
}

// One batch of W lanes from qs[0 .. n): lanes past n are copies of lane 0, which computes them bit for bit the
// same, so a copy never answers alone. Returns how many of the n are unusable (reported colliding).
inline std::size_t loadBatch(const JointVector* qs, std::size_t n, double (*q)[W], bool* ok) {
  std::size_t unusable = 0;
  for (std::size_t l = 0; l < W; ++l) {
    const JointVector& x = qs[l < n ? l : 0];
    ok[l] = usable(x);
    unusable += l < n && !ok[l];
    for (std::size_t j = 0; j < kDof; ++j) q[j][l] = ok[l] ? x[j] : 0.0;
  }
  return unusable;
}

// valid[i] for qs[0 .. count), W at a time; the last batch is filled up with copies of its first configuration.
inline void validBatch(const SphereModel& m, const JointVector* qs, std::size_t count, bool* valid) {
  for (std::size_t begin = 0; begin < count; begin += W) {
    const std::size_t n = std::min(W, count - begin);
    double q[kDof][W];
    bool ok[W];
    loadBatch(qs + begin, n, q, ok);
    const M hit = collides(m, q);
    for (std::size_t l = 0; l < n; ++l) valid[begin + l] = ok[l] && !Ops::lane(hit, l);
  }
}

// SphereChecker::findCollision: the first batch with a colliding lane, and some of its colliding lanes.
inline std::size_t findCollision(const SphereModel& m, const JointVector* qs, std::size_t count, bool* colliding,
                                 bool* certain) {
  for (std::size_t begin = 0; begin < count; begin += W) {
    const std::size_t n = std::min(W, count - begin);
    double q[kDof][W];
    bool ok[W];
    const bool unusable = loadBatch(qs + begin, n, q, ok) > 0;
    M deep = Ops::none();
    const M hit = unusable ? Ops::none() : certain ? collides<true, true>(m, q, &deep) : collides<true>(m, q);
    if (!unusable && !Ops::any(hit)) continue;
    for (std::size_t l = 0; l < n; ++l) {
      colliding[begin + l] = !ok[l] || Ops::lane(hit, l);
      // An unusable configuration is not finite or too large: the exact checker rejects the first kind only.
      if (certain) certain[begin + l] = ok[l] && Ops::lane(deep, l);
    }
    return begin;
  }
  return count;
}

// The lanes where a shape's inner spheres reach deep into a world object (innerDeep): collides<false, true>'s
// `certain`, without the sphere tests it runs first. Those add nothing here: an inner sphere lies inside its shape,
// which the shape's spheres cover, so where it reaches kCertainDepth into an object the spheres reach it too, with
// kCertainDepth to spare for rounding. Each object is first tested against a box holding the inner spheres' centres
// (as innerDeep tests them, plus kGateSlack for rounding), the cheap part of innerDeep.
inline M certainContacts(const SphereModel& m, const double (*q)[W]) {
  constexpr float kGateSlack = 1e-4f;
  Frame frames[RobotModel::kMaxLinks];
  F centre[checker_detail::kMaxMovingShapes][3];
  placeShapes(m, q, frames, centre);
  M sure = Ops::none();
  for (const std::uint8_t i : m.world_order) {
    const SphereShape& s = m.shapes[i];
    F rot_buffer[9];
    const F* rot = nullptr;
    for (std::uint32_t k = s.world_begin; k < s.world_end; ++k) {
      const SphereObject& o = m.objects[m.world[k]];
      const float reach =
          s.inner_radius + o.padding - static_cast<float>(SphereChecker::kMargin + SphereChecker::kCertainDepth);
      if (reach <= 0.0f) continue;
      const M gate = near(centre[i], o, reach + s.inner_offset + kGateSlack, true);
      if (!Ops::any(Ops::butNot(gate, sure))) continue;
      if (!rot) rot = shapeRotation(frames[s.frame], s, rot_buffer);
      sure = Ops::either(sure, Ops::both(gate, innerDeep(centre[i], rot, s, o)));
      if (Ops::all(sure)) return sure;
    }
  }
  return sure;
}

// SphereChecker::certainBatch: certain[i] where a contact of qs[i] with the world is certain, for every lane.
inline void certainBatch(const SphereModel& m, const JointVector* qs, std::size_t count, bool* certain) {
  for (std::size_t begin = 0; begin < count; begin += W) {
    const std::size_t n = std::min(W, count - begin);
    double q[kDof][W];
    bool ok[W];
    loadBatch(qs + begin, n, q, ok);  // an unusable lane is computed at zeros and answered false
    const M deep = certainContacts(m, q);
    for (std::size_t l = 0; l < n; ++l) certain[begin + l] = ok[l] && Ops::lane(deep, l);
  }
}

// SphereChecker::coverBatch: free[i] where qs[i] is free with the model grown as `grow` says.
inline void grownBatch(const SphereModel& m, const JointVector* qs, std::size_t count, const Growth& grow, bool* free) {
  for (std::size_t begin = 0; begin < count; begin += W) {
    const std::size_t n = std::min(W, count - begin);
    double q[kDof][W];
    bool ok[W];
    loadBatch(qs + begin, n, q, ok);
    const M hit = collides<false, false, true>(m, q, nullptr, &grow);
    for (std::size_t l = 0; l < n; ++l) free[begin + l] = ok[l] && !Ops::lane(hit, l);
  }
}
