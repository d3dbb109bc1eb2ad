#include "geometry/planar_shapes.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace trike::geometry {
namespace {

double cross(const Point& a, const Point& b) { return a.x() * b.y() - a.y() * b.x(); }
// > 0 when c lies left of the directed line a -> b.
double orient(const Point& a, const Point& b, const Point& c) { return cross(b - a, c - a); }

// The point of segment [a, b] nearest to p.
Point closest_on_segment(const Point& a, const Point& b, const Point& p) {
  const Point ab = b - a;
  const double len2 = ab.squaredNorm();
  if (len2 == 0.0) return a;
  const double t = std::clamp((p - a).dot(ab) / len2, 0.0, 1.0);
  return a + t * ab;
}

bool on_segment(const Point& a, const Point& b, const Point& p) {
  return std::min(a.x(), b.x()) <= p.x() && p.x() <= std::max(a.x(), b.x()) && std::min(a.y(), b.y()) <= p.y() &&
         p.y() <= std::max(a.y(), b.y());
}

// Closed segments [a, b] and [c, d] share at least one point (exact
// orientation signs; collinear overlaps count).
bool segments_intersect(const Point& a, const Point& b, const Point& c, const Point& d) {
  const double o1 = orient(a, b, c), o2 = orient(a, b, d), o3 = orient(c, d, a), o4 = orient(c, d, b);
  if (((o1 > 0 && o2 < 0) || (o1 < 0 && o2 > 0)) && ((o3 > 0 && o4 < 0) || (o3 < 0 && o4 > 0))) return true;
  return (o1 == 0 && on_segment(a, b, c)) || (o2 == 0 && on_segment(a, b, d)) || (o3 == 0 && on_segment(c, d, a)) ||
         (o4 == 0 && on_segment(c, d, b));
}

double segment_distance_m(const Point& a, const Point& b, const Point& c, const Point& d) {
  if (segments_intersect(a, b, c, d)) return 0.0;
  return std::min({(closest_on_segment(c, d, a) - a).norm(), (closest_on_segment(c, d, b) - b).norm(),
                   (closest_on_segment(a, b, c) - c).norm(), (closest_on_segment(a, b, d) - d).norm()});
}

const Point& vertex(const std::vector<Point>& v, std::size_t i) { return v[i % v.size()]; }

bool edges_cross(const Polygon& a, const Polygon& b) {
  const auto& va = a.vertices_m;
  const auto& vb = b.vertices_m;
  for (std::size_t i = 0; i < va.size(); ++i)
    for (std::size_t j = 0; j < vb.size(); ++j)
      if (segments_intersect(va[i], vertex(va, i + 1), vb[j], vertex(vb, j + 1))) return true;
  return false;
}

// The deepest vertex of `inner` inside `outer`: the largest distance from
// such a vertex to outer's boundary, 0 when none is inside.
double deepest_vertex_depth_m(const Polygon& inner, const Polygon& outer) {
  double depth = 0.0;
  for (const Point& p : inner.vertices_m) {
    const SurfacePoint s = nearest_surface_point(outer, p);
    if (s.signed_distance_m < 0.0) depth = std::max(depth, -s.signed_distance_m);
  }
  return depth;
}

}  // namespace

std::optional<std::string> polygon_defect(const std::vector<Point>& v) {
  for (std::size_t i = 0; i < v.size(); ++i)
    if (!v[i].allFinite()) return "vertex " + std::to_string(i) + " is not finite";
  if (v.size() < 3) return "a polygon needs at least 3 vertices, got " + std::to_string(v.size());
  const std::size_t n = v.size();
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j)
      if (v[i] == v[j]) return "vertices " + std::to_string(i) + " and " + std::to_string(j) + " coincide";
  // Edge i runs from v[i] to v[i+1]. Neighbouring edges share one vertex and
  // may touch only there: they intersect elsewhere only when collinear and
  // folding back, which the on-segment test of the far end catches.
  for (std::size_t i = 0; i < n; ++i) {
    const Point &a = v[i], &b = vertex(v, i + 1);
    for (std::size_t j = i + 1; j < n; ++j) {
      const Point &c = v[j], &d = vertex(v, j + 1);
      const bool next = j == i + 1, prev = (j + 1) % n == i;
      bool bad;
      if (next)
        bad = orient(a, b, d) == 0 && (on_segment(a, b, d) || on_segment(b, d, a));
      else if (prev)
        bad = orient(c, d, b) == 0 && (on_segment(c, d, b) || on_segment(a, b, c));
      else
        bad = segments_intersect(a, b, c, d);
      if (bad) return "edges " + std::to_string(i) + " and " + std::to_string(j) + " intersect";
    }
  }
  if (signed_area_m2(v) == 0.0) return "the polygon has zero area";
  return std::nullopt;
}

double signed_area_m2(const std::vector<Point>& v) {
  double twice = 0.0;
  for (std::size_t i = 0; i < v.size(); ++i) twice += cross(v[i], vertex(v, i + 1));
  return 0.5 * twice;
}

Polygon make_polygon(std::vector<Point> vertices_m) {
  if (signed_area_m2(vertices_m) < 0.0) std::reverse(vertices_m.begin(), vertices_m.end());
  return Polygon{std::move(vertices_m)};
}

Polygon box_polygon(const Point& center_m, double length_m, double width_m, double yaw_rad) {
  const Eigen::Matrix2d R = body_to_world(yaw_rad);
  const double hl = 0.5 * length_m, hw = 0.5 * width_m;
  Polygon p;
  for (const Point& corner : {Point(-hl, -hw), Point(hl, -hw), Point(hl, hw), Point(-hl, hw)})
    p.vertices_m.push_back(center_m + R * corner);
  return p;
}

Polygon wall_polygon(const Point& from_m, const Point& to_m, double thickness_m) {
  const Point along = to_m - from_m;
  return box_polygon(0.5 * (from_m + to_m), along.norm(), thickness_m, std::atan2(along.y(), along.x()));
}

bool contains(const Polygon& polygon, const Point& p) {
  const auto& v = polygon.vertices_m;
  bool inside = false;
  for (std::size_t i = 0, n = v.size(); i < n; ++i) {
    const Point &a = v[i], &b = vertex(v, i + 1);
    if (orient(a, b, p) == 0 && on_segment(a, b, p)) return true;
    // Crossing number: count edges straddling the horizontal line through p
    // whose crossing lies right of p.
    if ((a.y() > p.y()) != (b.y() > p.y())) {
      const double x = a.x() + (p.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y());
      if (x > p.x()) inside = !inside;
    }
  }
  return inside;
}

SurfacePoint nearest_surface_point(const Circle& circle, const Point& p) {
  const Point d = p - circle.center_m;
  const double r = d.norm();
  // At the centre every boundary point is nearest: take the one along +x.
  const Point direction = r > 0.0 ? Point(d / r) : Point(1.0, 0.0);
  return {circle.center_m + circle.radius_m * direction, r - circle.radius_m};
}

SurfacePoint nearest_surface_point(const Polygon& polygon, const Point& p) {
  const auto& v = polygon.vertices_m;
  SurfacePoint best{v.front(), std::numeric_limits<double>::infinity()};
  for (std::size_t i = 0; i < v.size(); ++i) {
    const Point q = closest_on_segment(v[i], vertex(v, i + 1), p);
    const double d = (q - p).norm();
    if (d < best.signed_distance_m) best = {q, d};
  }
  if (best.signed_distance_m > 0.0 && contains(polygon, p)) best.signed_distance_m = -best.signed_distance_m;
  return best;
}

Polygon placed_footprint(const Footprint& f, const Point& position_m, double heading_rad) {
  const Eigen::Matrix2d R = body_to_world(heading_rad);
  Polygon p;
  for (const Point& corner : {Point(f.rear_x_m, -f.half_width_m), Point(f.front_x_m, -f.half_width_m),
                              Point(f.front_x_m, f.half_width_m), Point(f.rear_x_m, f.half_width_m)})
    p.vertices_m.push_back(position_m + R * corner);
  return p;
}

double footprint_clearance_m(const Footprint& f, const Point& position_m, double heading_rad,
                             const Circle& circle) {
  // Circle centre in the body frame, then the Euclidean distance from that
  // point to the axis-aligned rectangle (zero inside it).
  const Point c = body_to_world(heading_rad).transpose() * (circle.center_m - position_m);
  const double dx = std::max({f.rear_x_m - c.x(), 0.0, c.x() - f.front_x_m});
  const double dy = std::max(std::abs(c.y()) - f.half_width_m, 0.0);
  return std::hypot(dx, dy) - circle.radius_m;
}

double footprint_clearance_m(const Footprint& f, const Point& position_m, double heading_rad,
                             const Polygon& polygon) {
  const Polygon body = placed_footprint(f, position_m, heading_rad);
  const bool overlap = edges_cross(body, polygon) || contains(polygon, body.vertices_m.front()) ||
                       contains(body, polygon.vertices_m.front());
  if (overlap) return -std::max(deepest_vertex_depth_m(body, polygon), deepest_vertex_depth_m(polygon, body));
  double gap = std::numeric_limits<double>::infinity();
  const auto& vb = body.vertices_m;
  const auto& vp = polygon.vertices_m;
  for (std::size_t i = 0; i < vb.size(); ++i)
    for (std::size_t j = 0; j < vp.size(); ++j)
      gap = std::min(gap, segment_distance_m(vb[i], vertex(vb, i + 1), vp[j], vertex(vp, j + 1)));
  return gap;
}

std::optional<double> ray_hit_m(const Polygon& polygon, const Point& origin, const Point& dir, double max_range) {
  if (contains(polygon, origin)) return 0.0;
  const auto& v = polygon.vertices_m;
  std::optional<double> first;
  for (std::size_t i = 0; i < v.size(); ++i) {
    // origin + t dir = a + s (b - a): Cramer's rule on the 2x2 system.
    const Point a = v[i], e = vertex(v, i + 1) - v[i];
    const double den = cross(dir, e);
    if (den == 0.0) continue;  // parallel: a collinear edge is reached through its neighbours' ends
    const Point w = a - origin;
    const double t = cross(w, e) / den, s = cross(w, dir) / den;
    if (t >= 0.0 && t <= max_range && s >= 0.0 && s <= 1.0 && (!first || t < *first)) first = t;
  }
  return first;
}

bool is_convex(const Polygon& polygon) {
  const auto& v = polygon.vertices_m;
  for (std::size_t i = 0; i < v.size(); ++i)
    if (orient(v[i], vertex(v, i + 1), vertex(v, i + 2)) < 0.0) return false;
  return true;
}

std::vector<Polygon> convex_decomposition(const Polygon& polygon) {
  const auto& v = polygon.vertices_m;
  if (is_convex(polygon)) return {polygon};

  // Ear clipping on vertex indices: an ear is a convex vertex whose triangle
  // with its neighbours holds no other remaining vertex (boundary included).
  // A simple polygon always has an ear (two, by Meisters' theorem), so each
  // pass removes one vertex.
  std::vector<std::vector<std::size_t>> pieces;
  std::vector<std::size_t> ring(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) ring[i] = i;
  while (ring.size() > 3) {
    bool clipped = false;
    for (std::size_t k = 0; k < ring.size() && !clipped; ++k) {
      const std::size_t ip = ring[(k + ring.size() - 1) % ring.size()], i = ring[k], in = ring[(k + 1) % ring.size()];
      if (orient(v[ip], v[i], v[in]) <= 0.0) continue;
      bool empty = true;
      for (std::size_t j : ring) {
        if (j == ip || j == i || j == in) continue;
        if (orient(v[ip], v[i], v[j]) >= 0.0 && orient(v[i], v[in], v[j]) >= 0.0 &&
            orient(v[in], v[ip], v[j]) >= 0.0) {
          empty = false;
          break;
        }
      }
      if (!empty) continue;
      pieces.push_back({ip, i, in});
      ring.erase(ring.begin() + static_cast<std::ptrdiff_t>(k));
      clipped = true;
    }
    if (!clipped) break;  // only with collinear runs left: keep the rest as one piece
  }
  pieces.push_back(ring);

  // Hertel–Mehlhorn: merge two pieces across a shared diagonal whenever the
  // union stays convex. A diagonal a -> b of one piece is b -> a in the other.
  auto as_polygon = [&](const std::vector<std::size_t>& idx) {
    Polygon p;
    for (std::size_t i : idx) p.vertices_m.push_back(v[i]);
    return p;
  };
  bool merged = true;
  while (merged) {
    merged = false;
    for (std::size_t p = 0; p < pieces.size() && !merged; ++p) {
      for (std::size_t q = p + 1; q < pieces.size() && !merged; ++q) {
        const auto& P = pieces[p];
        const auto& Q = pieces[q];
        for (std::size_t s = 0; s < P.size() && !merged; ++s) {
          const std::size_t a = P[s], b = P[(s + 1) % P.size()];
          const auto at = std::find(Q.begin(), Q.end(), b);
          if (at == Q.end() || Q[(static_cast<std::size_t>(at - Q.begin()) + 1) % Q.size()] != a) continue;
          // Union: P from b round to a, then Q from a round to b, both ends
          // excluded on Q's side.
          std::vector<std::size_t> u;
          for (std::size_t k = 0; k < P.size(); ++k) u.push_back(P[(s + 1 + k) % P.size()]);
          const std::size_t qa = (static_cast<std::size_t>(at - Q.begin()) + 1) % Q.size();
          for (std::size_t k = 1; k + 1 < Q.size(); ++k) u.push_back(Q[(qa + k) % Q.size()]);
          if (!is_convex(as_polygon(u))) continue;
          pieces[p] = std::move(u);
          pieces.erase(pieces.begin() + static_cast<std::ptrdiff_t>(q));
          merged = true;
        }
      }
    }
  }
  std::vector<Polygon> out;
  for (const auto& idx : pieces) out.push_back(as_polygon(idx));
  return out;
}

}  // namespace trike::geometry
