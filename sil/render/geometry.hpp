// Pinhole geometry of the structured-light unit: camera rays, the projector's mapping of a
// world point to a mask pixel, and ray casting against the floor and vertical prisms.
//
// Frames: world x along the guide path, y left, z up (metres). The vehicle frame has x forward
// from the vehicle's centre; camera and projector sit at (optics.mount_x_m, 0) in it, the
// projector vertically above the camera. Image column u grows to the right of the view (world
// -y when the vehicle heads along +x), row v grows downwards; pixel centres are at +0.5.
#pragma once

#include "camera/camera.hpp"

#include <cmath>
#include <optional>

namespace oa::sil::render_geom
{

struct vec3 {
	double x = 0.0, y = 0.0, z = 0.0;
};
inline vec3 operator+(vec3 a, vec3 b)
{
	return {a.x + b.x, a.y + b.y, a.z + b.z};
}
inline vec3 operator-(vec3 a, vec3 b)
{
	return {a.x - b.x, a.y - b.y, a.z - b.z};
}
inline vec3 operator*(double k, vec3 a)
{
	return {k * a.x, k * a.y, k * a.z};
}
inline double dot(vec3 a, vec3 b)
{
	return a.x * b.x + a.y * b.y + a.z * b.z;
}
inline double norm(vec3 a)
{
	return std::sqrt(dot(a, a));
}
inline vec3 unit(vec3 a)
{
	const double n = norm(a);
	return n > 0.0 ? (1.0 / n) * a : a;
}

struct ray {
	vec3 origin;
	vec3 dir; // unit length
};

// What a ray hit. kind: floor (z = 0), side (a vertical face of solid `index`), top (the top
// face of solid `index`).
enum class hit_kind { none, floor, side, top };

struct hit {
	hit_kind kind = hit_kind::none;
	double t_m = 0.0;      // distance along the ray
	vec3 p;		       // the point
	vec3 n;		       // unit normal, facing the ray
	int index = -1;	       // solid index (side, top) or marking index (floor, -1: bare floor)
	double face_s_m = 0.0; // side: distance along the footprint's perimeter from vertex 0
};

// The pinhole model of one unit mounted on a vehicle at a pose.
class unit_geometry
{
      public:
	explicit unit_geometry(const optics &o);

	void set_pose(const pose2d &pose);

	// Camera focal lengths, pixels.
	double fx() const
	{
		return fx_;
	}
	double fy() const
	{
		return fy_;
	}

	vec3 camera_pos() const
	{
		return cam_;
	}
	vec3 projector_pos() const
	{
		return proj_;
	}

	// The camera ray through image point (u, v) (pixel units, continuous: pixel centres at
	// integer + 0.5).
	ray camera_ray(double u, double v) const;

	// Where the projector throws world point p: mask pixel coordinates (continuous, the
	// same convention) if p is inside its frustum, otherwise nothing. width/height: the mask.
	// clip false: the same mapping for any point in front of the projector, inside its
	// frustum or not (the mask's period is a property of the projection, lit or not).
	std::optional<std::array<double, 2>> projector_pixel(vec3 p, int width, int height,
							     bool clip = true) const;

	const optics &cfg() const
	{
		return o_;
	}

      private:
	optics o_;
	double fx_, fy_, fxp_, fyp_;
	double cos_h_ = 1.0, sin_h_ = 0.0;
	vec3 cam_, proj_;
	vec3 c_fwd_, c_right_, c_down_; // camera axes, vehicle frame
	vec3 p_fwd_, p_right_, p_down_; // projector axes, vehicle frame
	vec3 to_world(vec3 v) const;
	vec3 to_vehicle(vec3 w) const;
};

// A scene with what every ray needs precomputed: each solid's winding, edge lengths and
// bounding box. Holds a pointer to the scene, which must outlive it.
struct prepared_solid {
	double orient = 1.0; // +1 counter-clockwise footprint, -1 clockwise
	double xmin = 0.0, xmax = 0.0, ymin = 0.0, ymax = 0.0;
	std::vector<double> edge_len_m;
};
struct prepared_scene {
	const scene *s = nullptr;
	std::vector<prepared_solid> solids;
};
prepared_scene prepare(const scene &s);

// Nearest hit of a ray with the floor (markings decide `index`) and the solids' sides and
// tops, with t in (t_min, t_max). include_floor: false for a ray reflected off the floor.
hit cast(const prepared_scene &ps, const ray &r, double t_min, double t_max, bool include_floor);
hit cast(const scene &s, const ray &r, double t_min, double t_max, bool include_floor);

// True if any solid blocks the open segment from a to b (used for projector shadows).
bool occluded(const prepared_scene &ps, vec3 a, vec3 b);
bool occluded(const scene &s, vec3 a, vec3 b);

// True if point (x, y) is inside the polygon (even-odd rule).
bool inside_polygon(const std::vector<std::array<double, 2>> &poly, double x, double y);

} // namespace oa::sil::render_geom
