// The points a drawn line goes through: as few of a polyline's as keep it within a tolerance of all
// of them. Each segment of a line is a capsule of hundreds of triangles in the scene, and a trace is
// thousands of logged points, mostly along straight or gently curved stretches.
#pragma once

#include <cstddef>
#include <vector>

#include <Eigen/Dense>

namespace robosim::render {

// Indices into p (ascending; the first and last point always among them) such that every point
// between two consecutive ones lies within tol_m of the segment joining them [m], with at most
// max_segments segments (where more would be needed, every k-th of them: the drawing's budget). The
// points are first thinned to every k-th, at most 4 x max_segments + 1 of them, so that the cost is
// bounded whatever the length of p. p must have at least one point.
std::vector<size_t> simplifiedLine(const std::vector<Eigen::Vector3d>& p, double tol_m, size_t max_segments);

// The distance from p to the segment a-b [m].
double distanceToSegment(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b);

}  // namespace robosim::render
