#include "world/world.hpp"

#include "scenario/scene.hpp"
#include "common/units.hpp"

#include <box2d/box2d.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

namespace oa::sil
{

namespace
{

using units::pi;
constexpr double deg = pi / 180.0;
constexpr std::uintptr_t tag_vehicle = 1;
constexpr std::uintptr_t tag_obstacle = 0x10000; // + index
constexpr std::uintptr_t tag_wall = 0x20000;	 // + index

using pt = std::array<double, 2>;

double cross(const pt &o, const pt &a, const pt &b)
{
	return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
}

bool inside_triangle(const pt &p, const pt &a, const pt &b, const pt &c)
{
	return cross(a, b, p) >= 0.0 && cross(b, c, p) >= 0.0 && cross(c, a, p) >= 0.0;
}

// Ear clipping of a simple counter-clockwise polygon into triangles (Box2D holds only convex
// polygons of up to 8 vertices).
std::vector<std::array<pt, 3>> triangulate(std::vector<pt> p)
{
	std::vector<std::array<pt, 3>> out;
	size_t guard = 0;
	while (p.size() > 3 && guard++ < 10000) {
		bool clipped = false;
		for (size_t i = 0; i < p.size(); ++i) {
			const pt &a = p[(i + p.size() - 1) % p.size()];
			const pt &b = p[i];
			const pt &c = p[(i + 1) % p.size()];
			if (cross(a, b, c) <= 1e-12) {
				continue; // reflex or degenerate corner
			}
			bool ear = true;
			for (size_t j = 0; j < p.size() && ear; ++j) {
				const pt &q = p[j];
				if (&q == &a || &q == &b || &q == &c) {
					continue;
				}
				ear = !inside_triangle(q, a, b, c);
			}
			if (ear) {
				out.push_back({a, b, c});
				p.erase(p.begin() + static_cast<std::ptrdiff_t>(i));
				clipped = true;
				break;
			}
		}
		if (!clipped) {
			break; // not simple; take what we have
		}
	}
	if (p.size() == 3) {
		out.push_back({p[0], p[1], p[2]});
	}
	return out;
}

// Standard normal deviate from a 64-bit Mersenne twister, by Box-Muller written out so that
// the sequence does not depend on the standard library's distribution implementation.
double normal(std::mt19937_64 &rng)
{
	const double u1 = (static_cast<double>(rng() >> 11) + 1.0) * (1.0 / 9007199254740993.0);
	const double u2 = static_cast<double>(rng() >> 11) * (1.0 / 9007199254740992.0);
	return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * pi * u2);
}

} // namespace

struct world::impl : b2ContactListener {
	world &w;
	b2World b2w{b2Vec2(0.0f, 0.0f)};
	b2Body *vehicle = nullptr;
	std::vector<b2Body *> obstacles; // one per scenario obstacle
	std::mt19937_64 rng;

	explicit impl(world &owner, std::uint64_t seed) : w(owner), rng(seed ^ 0x5eedF00dULL)
	{
		b2w.SetContactListener(this);
		b2w.SetAllowSleeping(false);
	}

	void BeginContact(b2Contact *c) override
	{
		const std::uintptr_t a = c->GetFixtureA()->GetBody()->GetUserData().pointer;
		const std::uintptr_t b = c->GetFixtureB()->GetBody()->GetUserData().pointer;
		if (a != tag_vehicle && b != tag_vehicle) {
			return;
		}
		const std::uintptr_t other = a == tag_vehicle ? b : a;
		contact_record r;
		r.t_ns = w.t_ns_;
		b2WorldManifold m;
		c->GetWorldManifold(&m);
		const b2Vec2 p =
		    c->GetManifold()->pointCount > 0 ? m.points[0] : vehicle->GetPosition();
		r.where_m = {static_cast<double>(p.x), static_cast<double>(p.y)};
		if (other >= tag_wall) {
			r.wall = static_cast<int>(other - tag_wall);
			r.detail = "walls[" + std::to_string(r.wall) + "]";
		} else {
			r.obstacle = static_cast<int>(other - tag_obstacle);
			r.detail =
			    "obstacles[" + std::to_string(r.obstacle) + "] (" +
			    to_string(w.sc_.obstacles[static_cast<size_t>(r.obstacle)].shape) + ")";
		}
		w.contacts_.push_back(r);
	}

	void add_polygon(b2Body *body, const std::vector<pt> &poly)
	{
		for (const auto &tri : triangulate(poly)) {
			b2Vec2 v[3];
			for (int i = 0; i < 3; ++i) {
				v[i].Set(static_cast<float>(tri[static_cast<size_t>(i)][0]),
					 static_cast<float>(tri[static_cast<size_t>(i)][1]));
			}
			if (std::fabs(cross(tri[0], tri[1], tri[2])) < 1e-5) {
				continue;
			}
			b2PolygonShape s;
			s.Set(v, 3);
			b2FixtureDef fd;
			fd.shape = &s;
			fd.friction = 0.5f;
			body->CreateFixture(&fd);
		}
	}
};

world::world(const vehicle_params &vp, const scenario &sc, std::uint64_t seed, std::int64_t step_ns)
    : impl_(std::make_unique<impl>(*this, seed)), vp_(vp), sc_(sc), step_ns_(step_ns)
{
	if (step_ns_ <= 0) {
		throw std::invalid_argument("world: physics step must be > 0");
	}
	b2World &b2w = impl_->b2w;

	b2BodyDef bd;
	bd.type = b2_dynamicBody;
	bd.position.Set(static_cast<float>(sc.vehicle_x_m), static_cast<float>(sc.vehicle_y_m));
	bd.angle = static_cast<float>(sc.vehicle_heading_deg * deg);
	bd.userData.pointer = tag_vehicle;
	bd.allowSleep = false;
	impl_->vehicle = b2w.CreateBody(&bd);
	b2PolygonShape box;
	box.SetAsBox(static_cast<float>(0.5 * vp.length_m), static_cast<float>(0.5 * vp.width_m));
	b2FixtureDef fd;
	fd.shape = &box;
	fd.density = 1.0f;
	fd.friction = 0.3f;
	impl_->vehicle->CreateFixture(&fd);
	b2MassData md;
	md.mass = static_cast<float>(vp.mass_kg);
	md.center.SetZero();
	md.I = static_cast<float>(vp.inertia_kg_m2);
	impl_->vehicle->SetMassData(&md);

	for (size_t i = 0; i < sc.obstacles.size(); ++i) {
		const obstacle &o = sc.obstacles[i];
		b2BodyDef od;
		od.type = o.motion.empty() ? b2_staticBody : b2_kinematicBody;
		od.userData.pointer = tag_obstacle + i;
		b2Body *body = b2w.CreateBody(&od);
		if (o.shape == shape_kind::cylinder) {
			b2CircleShape c;
			c.m_p.Set(static_cast<float>(o.x_m), static_cast<float>(o.y_m));
			c.m_radius = static_cast<float>(o.radius_m);
			b2FixtureDef cf;
			cf.shape = &c;
			body->CreateFixture(&cf);
		} else {
			impl_->add_polygon(body, obstacle_footprint(o, -1e9));
		}
		if (body->GetFixtureList() == nullptr) {
			throw std::invalid_argument("obstacles[" + std::to_string(i) +
						    "]: footprint is degenerate");
		}
		// body origin = offset of the reference point from its declared place
		const pt d0 = obstacle_offset_at(o, 0.0);
		const pt dm = obstacle_offset_at(o, -1e9);
		body->SetTransform(
		    b2Vec2(static_cast<float>(d0[0] - dm[0]), static_cast<float>(d0[1] - dm[1])),
		    0.0f);
		impl_->obstacles.push_back(body);
	}
	for (size_t i = 0; i < sc.walls.size(); ++i) {
		b2BodyDef wd;
		wd.type = b2_staticBody;
		wd.userData.pointer = tag_wall + i;
		b2Body *body = b2w.CreateBody(&wd);
		impl_->add_polygon(body, wall_footprint(sc.walls[i]));
	}
}

world::~world() = default;

void world::set_wheel_torque(int w, double torque_nm)
{
	if (w == 0 || w == 1) {
		torque_[static_cast<size_t>(w)] = std::isfinite(torque_nm) ? torque_nm : 0.0;
	}
}

void world::set_wheel_speed(int w, double omega_rad_s)
{
	if (w == 0 || w == 1) {
		speed_cmd_[static_cast<size_t>(w)] = std::isfinite(omega_rad_s) ? omega_rad_s : 0.0;
		speed_drive_ = true;
	}
}

double world::wheel_load_torque_nm(int w) const
{
	const double radius =
	    0.5 * vp_.wheel_diameter_m * (w == 1 ? vp_.wheel_diameter_ratio : 1.0);
	return 0.5 * vp_.caster_drag_n_s_m * wheel_ground_speed_m_s(w) * radius;
}

std::array<double, 2> world::wheel_position_m(int w) const
{
	const b2Vec2 local(0.0f, static_cast<float>((w == 0 ? 0.5 : -0.5) * vp_.track_m));
	const b2Vec2 p = impl_->vehicle->GetWorldPoint(local);
	return {static_cast<double>(p.x), static_cast<double>(p.y)};
}

void world::step()
{
	b2Body *v = impl_->vehicle;
	const double dt = static_cast<double>(step_ns_) * 1e-9;
	const double t_next = static_cast<double>(t_ns_ + step_ns_) * 1e-9;

	// moving obstacles: velocity that lands them on their path at the end of the step
	for (size_t i = 0; i < impl_->obstacles.size(); ++i) {
		const obstacle &o = sc_.obstacles[i];
		if (o.motion.empty()) {
			continue;
		}
		b2Body *b = impl_->obstacles[i];
		const pt dm = obstacle_offset_at(o, -1e9);
		const pt d = obstacle_offset_at(o, t_next);
		const b2Vec2 now = b->GetPosition();
		b->SetLinearVelocity(
		    b2Vec2(static_cast<float>((d[0] - dm[0] - static_cast<double>(now.x)) / dt),
			   static_cast<float>((d[1] - dm[1] - static_cast<double>(now.y)) / dt)));
	}

	const double radius[2] = {0.5 * vp_.wheel_diameter_m,
				  0.5 * vp_.wheel_diameter_m * vp_.wheel_diameter_ratio};
	if (speed_drive_) {
		step_speed_drive(dt, radius);
		return;
	}
	const b2Vec2 fwd = v->GetWorldVector(b2Vec2(1.0f, 0.0f));
	const b2Vec2 left = v->GetWorldVector(b2Vec2(0.0f, 1.0f));
	const b2Vec2 vel = v->GetLinearVelocity();

	// side slip: remove the lateral velocity of the axle (through the centre of mass),
	// limited by friction
	const double v_lat = static_cast<double>(b2Dot(vel, left));
	double j_lat = -vp_.mass_kg * v_lat;
	const double j_max = vp_.lateral_mu * vp_.mass_kg * 9.81 * dt;
	j_lat = std::max(-j_max, std::min(j_max, j_lat));
	v->ApplyLinearImpulseToCenter(static_cast<float>(j_lat) * left, true);

	// drive forces at the wheel contact points
	for (int w = 0; w < 2; ++w) {
		const double f = torque_[static_cast<size_t>(w)] / radius[w];
		const auto p = wheel_position_m(w);
		v->ApplyForce(static_cast<float>(f) * fwd,
			      b2Vec2(static_cast<float>(p[0]), static_cast<float>(p[1])), true);
	}
	// casters: light drag
	const b2Vec2 v_now = v->GetLinearVelocity();
	v->ApplyForceToCenter(static_cast<float>(-vp_.caster_drag_n_s_m) * v_now, true);
	v->ApplyTorque(static_cast<float>(-vp_.caster_drag_n_m_s *
					  static_cast<double>(v->GetAngularVelocity())),
		       true);

	impl_->b2w.Step(static_cast<float>(dt), 8, 3);
	t_ns_ += step_ns_;

	// wheels roll with the ground; the slip process perturbs what the encoder sees
	const double a = std::exp(-dt / vp_.slip_tau_s);
	const double b = vp_.slip_sigma * std::sqrt(1.0 - a * a);
	const b2Vec2 fwd2 = v->GetWorldVector(b2Vec2(1.0f, 0.0f));
	for (int w = 0; w < 2; ++w) {
		const auto p = wheel_position_m(w);
		const b2Vec2 vp = v->GetLinearVelocityFromWorldPoint(
		    b2Vec2(static_cast<float>(p[0]), static_cast<float>(p[1])));
		const double ground = static_cast<double>(b2Dot(vp, fwd2));
		auto &s = slip_[static_cast<size_t>(w)];
		if (vp_.slip_sigma > 0.0) {
			s = a * s + b * normal(impl_->rng);
		}
		const double omega = ground / radius[w] * (1.0 + s);
		wheel_ground_[static_cast<size_t>(w)] = ground;
		wheel_omega_[static_cast<size_t>(w)] = omega;
		wheel_angle_rad_[static_cast<size_t>(w)] += omega * dt;
	}
}

void world::step_speed_drive(double dt, const double radius[2])
{
	b2Body *v = impl_->vehicle;
	const double a = std::exp(-dt / vp_.slip_tau_s);
	const double b = vp_.slip_sigma * std::sqrt(1.0 - a * a);
	double ground[2];
	for (int w = 0; w < 2; ++w) {
		auto &s = slip_[static_cast<size_t>(w)];
		if (vp_.slip_sigma > 0.0) {
			s = a * s + b * normal(impl_->rng);
		}
		const double omega = speed_cmd_[static_cast<size_t>(w)];
		ground[w] = omega * radius[w] * (1.0 - s);
		wheel_omega_[static_cast<size_t>(w)] = omega;
		wheel_ground_[static_cast<size_t>(w)] = ground[w];
		wheel_angle_rad_[static_cast<size_t>(w)] += omega * dt;
	}
	const double speed = 0.5 * (ground[0] + ground[1]);
	const double yaw_rate = (ground[1] - ground[0]) / vp_.track_m;
	// velocity at the mid-step heading, so that a steady turn follows its arc
	const double h = static_cast<double>(v->GetAngle()) + 0.5 * yaw_rate * dt;
	v->SetLinearVelocity(b2Vec2(static_cast<float>(speed * std::cos(h)),
				    static_cast<float>(speed * std::sin(h))));
	v->SetAngularVelocity(static_cast<float>(yaw_rate));
	impl_->b2w.Step(static_cast<float>(dt), 8, 3);
	t_ns_ += step_ns_;
}

pose2d world::pose() const
{
	const b2Vec2 p = impl_->vehicle->GetPosition();
	return {static_cast<double>(p.x), static_cast<double>(p.y),
		static_cast<double>(impl_->vehicle->GetAngle())};
}

double world::forward_speed_m_s() const
{
	const b2Body *v = impl_->vehicle;
	return static_cast<double>(
	    b2Dot(v->GetLinearVelocity(), v->GetWorldVector(b2Vec2(1.0f, 0.0f))));
}

double world::lateral_speed_m_s() const
{
	const b2Body *v = impl_->vehicle;
	return static_cast<double>(
	    b2Dot(v->GetLinearVelocity(), v->GetWorldVector(b2Vec2(0.0f, 1.0f))));
}

double world::yaw_rate_rad_s() const
{
	return static_cast<double>(impl_->vehicle->GetAngularVelocity());
}

scene world::scene_now() const
{
	return scenario_scene(sc_, static_cast<double>(t_ns_) * 1e-9);
}

std::vector<pose2d> world::obstacle_poses() const
{
	std::vector<pose2d> out;
	const double t = static_cast<double>(t_ns_) * 1e-9;
	for (const obstacle &o : sc_.obstacles) {
		const point2 at = obstacle_position_at(o, t);
		out.push_back({at[0], at[1], o.yaw_deg * deg});
	}
	return out;
}

} // namespace oa::sil
