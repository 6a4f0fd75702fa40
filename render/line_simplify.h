// The points a drawn line goes through: as few of a polyline's as keep it within a tolerance of all
// of them. Each segment of a line is a capsule of hundreds of triangles in the scene, and a trace is
// thousands of logged points, mostly along straight or gently curved stretches.
#pragma once

#include <cstddef>
#include <vector>

#include <Eigen/Dense>

namespace robosim::render {

// Indices into p (ascending; the first and last point always among them), with at most max_segments
// segments between them. The points are first thinned to every k-th (k the least that leaves at most
// 4 x max_segments + 1), so that the cost is bounded whatever the length of p; every thinned point
// between two consecutive indices then lies within tol_m of the segment joining them [m] (where that
// takes more than max_segments segments, every k-th of them: the drawing's budget). A long trace's
// points between thinned ones are not looked at: a wiggle narrower than the thinning's stride is lost.
std::vector<size_t> simplifiedLine(const std::vector<Eigen::Vector3d>& p, double tol_m, size_t max_segments);

// The distance from p to the segment a-b [m].
double distanceToSegment(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b);

}  // namespace robosim::render
