#pragma once
// The catenoid between two coaxial circular rims of radius R a distance d apart (paper Figs. 13,
// 17; Appendix B): r(z) = a cosh(z/a), z measured from the mid-plane, with the neck radius a
// solving R = a cosh(d/(2a)). With t = d/(2a) that is cosh(t)/t = 2R/d, which has two roots for
// d/(2R) below the Laplace limit 1/min(cosh t/t) = 0.662743... (the minimum sits at t tanh t = 1,
// t* = 1.19968) and none above. The larger neck radius (the smaller t) is the stable catenoid.
#include <optional>

namespace tfsph {

// d/D (separation over rim diameter) beyond which no catenoid spans the rims: 0.6627434193...
double catenoid_laplace_limit();

// The neck radius a of the stable catenoid (the larger root), or nullopt beyond the Laplace
// limit. rim_radius R > 0, separation d >= 0 (d = 0 gives a = R). Bisection to round-off.
std::optional<double> catenoid_neck_radius(double rim_radius, double separation);

// r(z) = a cosh(z/a).
double catenoid_radius(double neck_radius, double z);

}  // namespace tfsph
