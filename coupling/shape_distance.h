// How far one cell shape is from another (docs/physics.md section 5): the symmetric Hausdorff
// distance and the mean distance between the two closed contours, and the differences of their
// area, perimeter and deformation indices. The reference is the second shape (the finest SPH run,
// the immersed-boundary capsule).
#pragma once

#include "sph/contour.h"

namespace coupling {

struct ShapeDistance {
  double hausdorff = 0.0;  // max(sup_{a in A} d(a, B), sup_{b in B} d(b, A)), m
  double mean = 0.0;       // (int_A d(a, B) ds + int_B d(b, A) ds) / (L_A + L_B), m
  double area_difference = 0.0, perimeter_difference = 0.0;  // A / A_ref - 1, L / L_ref - 1
  double di_extents_difference = 0.0, di_axes_difference = 0.0;  // DI - DI_ref, both definitions
};

// The distance from (px, py) to the closed polyline (the nearest point of any edge).
double distance_to_contour(const sph::Contour& contour, double px, double py);

// Every edge sampled at `samples_per_edge` equally spaced points (its first vertex included) for
// the sup and the arc-length integral. Throws std::invalid_argument for a contour with fewer than
// three vertices or samples_per_edge < 1.
ShapeDistance compare_shapes(const sph::Contour& shape, const sph::Contour& reference, int samples_per_edge = 8);

// The contour translated so that the centroid of its area lies at (cx, cy): shapes compared at a
// common centre, where the question is the shape and not the position.
sph::Contour centred(const sph::Contour& contour, double cx, double cy);

}  // namespace coupling
