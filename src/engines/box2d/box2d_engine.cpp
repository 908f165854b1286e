#include "engines/box2d/box2d_engine.hpp"

#include <algorithm>
#include <chrono>
#include <stdexcept>

#include "engines/box2d/fixture_tags.hpp"
#include "geometry/rigid_surfaces.hpp"
#include "motion/motion.hpp"
#include "observers/wall_clock.hpp"
#include "scenario/derived.hpp"

namespace soilbin::box2d {

// Box2D must not answer contacts itself: every touching contact (walls and
// tools; disc pairs get none) is disabled before its solver sees it (the flag
// is set again on each update).
class Box2dEngine::Listener final : public b2ContactListener {
public:
    void PreSolve(b2Contact* contact, const b2Manifold*) override { contact->SetEnabled(false); }
};

Box2dEngine::Box2dEngine(const Scenario& scenario, World world)
    : Box2dEngine(scenario, std::move(world),
                  UnitScale::for_length(scenario.box2d.units_per_m, -0.5 * scenario.bin.depth_m)) {}

Box2dEngine::Box2dEngine(const Scenario& scenario, World world, const UnitScale& scale)
    : scenario_(scenario),
      world_(std::move(world)),
      scale_(scale),
      laws_(contact_laws(scenario, world_.tools)),
      dt_s_(scenario.run.dt_s),
      implicit_damping_(scenario.contact.damping == DampingScheme::implicit_per_disc),
      loads_(implicit_damping_),
      listener_(std::make_unique<Listener>()) {
    start_tool_velocities(world_, dt_s_);

    const std::size_t n = world_.discs.size();
    bonds_of_disc_.assign(n, {});
    for (std::size_t b = 0; b < world_.bonds.size(); ++b) {
        bonds_of_disc_[world_.bonds.first(b)].push_back(static_cast<std::int32_t>(b));
        bonds_of_disc_[world_.bonds.second(b)].push_back(static_cast<std::int32_t>(b));
    }
    wall_history_.assign(kWallCount, std::vector<History>(n));
    tool_history_.assign(world_.tools.size(), std::vector<History>(n));
    loads_.begin_step(world_.discs);  // sized once; each step sets every sum afresh
    create_bodies();
    list_pairs();
}

Box2dEngine::~Box2dEngine() = default;

void Box2dEngine::create_bodies() {
    b2world_ = std::make_unique<b2World>(b2Vec2(0.0f, 0.0f));  // gravity comes with the bond layer's loads
    b2world_->SetAllowSleeping(false);                         // a sleeping body would drop the forces applied to it
    b2world_->SetContinuousPhysics(false);
    b2world_->SetWarmStarting(false);  // no constraint carries an impulse (see join_discs_in_one_island)
    b2world_->SetContactListener(listener_.get());

    const Discs& d = world_.discs;
    for (std::size_t k = 0; k < d.size(); ++k) {
        b2BodyDef def;
        def.type = b2_dynamicBody;
        def.position = scale_.position(d.position(k));
        def.angle = static_cast<float>(d.angle_rad[k]);
        def.linearVelocity = scale_.offset(d.velocity(k));
        def.angularVelocity = static_cast<float>(d.w_rad_per_s[k]);
        def.allowSleep = false;
        def.bullet = false;
        b2Body* body = b2world_->CreateBody(&def);
        b2CircleShape circle;
        circle.m_radius = scale_.length(d.r_m[k]);
        b2FixtureDef fixture;
        fixture.shape = &circle;
        fixture.userData.pointer = tag(Part::disc, k);
        body->CreateFixture(&fixture);
        // After the last fixture: CreateFixture would reset the mass data.
        b2MassData mass;
        mass.mass = static_cast<float>(d.m_kg[k]);
        mass.center = b2Vec2(0.0f, 0.0f);
        mass.I = scale_.inertia(d.inertia_kgm2[k]);
        body->SetMassData(&mass);
        disc_bodies_.push_back(body);
    }

    join_discs_in_one_island();

    for (std::size_t t = 0; t < world_.tools.size(); ++t) {
        const Tool& tool = world_.tools[t];
        b2BodyDef def;
        def.type = b2_kinematicBody;
        def.position = scale_.offset(tool.offset_m);
        b2Body* body = b2world_->CreateBody(&def);
        for (const ConvexPiece& piece : tool.settings.pieces) {
            std::vector<b2Vec2> vertices;
            for (const Vec2& v : piece.vertices_m) vertices.push_back(scale_.position(v));
            b2PolygonShape polygon;
            polygon.Set(vertices.data(), static_cast<int32>(vertices.size()));
            polygon.m_radius = 0.0f;  // no skin: the surface is where the scenario says
            b2FixtureDef fixture;
            fixture.shape = &polygon;
            fixture.userData.pointer = tag(Part::tool, t);
            body->CreateFixture(&fixture);
        }
        tool_bodies_.push_back(body);
    }

    // The bin: three thick static boxes just outside its left, right and bottom sides.
    const double half = 0.5 * scenario_.bin.width_m, depth = scenario_.bin.depth_m, thick = 0.05;
    const double top = scenario_.bin.depth_m;  // walls reach well above the surface
    b2BodyDef def;
    def.type = b2_staticBody;
    b2Body* walls = b2world_->CreateBody(&def);
    const Box sides[kWallCount] = {{{-half - thick, -depth - thick}, {-half, top}},
                                   {{half, -depth - thick}, {half + thick, top}},
                                   {{-half - thick, -depth - thick}, {half + thick, -depth}}};
    for (int w = 0; w < kWallCount; ++w) {
        const b2Vec2 lo = scale_.position(sides[w].lo), hi = scale_.position(sides[w].hi);
        b2PolygonShape box;
        box.SetAsBox(0.5f * (hi.x - lo.x), 0.5f * (hi.y - lo.y), 0.5f * (lo + hi), 0.0f);
        box.m_radius = 0.0f;
        b2FixtureDef fixture;
        fixture.shape = &box;
        fixture.userData.pointer = tag(Part::wall, static_cast<std::size_t>(w));
        walls->CreateFixture(&fixture);
    }
    broadphase_.attach(*b2world_, disc_bodies_);
    b2world_->SetContactFilter(&broadphase_);
}

// Box2D 2.4.1 solves each island on its own, with seven reads of the clock
// for its profile: with no contact enabled, every disc would be an island of
// its own, and the clock alone would cost more than the integration. A chain
// of friction joints of zero strength (maximum force and torque 0) makes the
// discs one island. The joints do nothing: Box2D steps with no velocity or
// position iterations, so it never asks them for an impulse, and warm
// starting is off, so none is carried; they still let their discs collide
// (collideConnected), so the broad phase reports their pairs. A run gives the
// same bits with and without the chain (measured on the paper bed).
void Box2dEngine::join_discs_in_one_island() {
    for (std::size_t k = 1; k < disc_bodies_.size(); ++k) {
        b2FrictionJointDef chain;
        chain.bodyA = disc_bodies_[k - 1];
        chain.bodyB = disc_bodies_[k];
        chain.collideConnected = true;
        chain.maxForce = 0.0f;
        chain.maxTorque = 0.0f;
        b2world_->CreateJoint(&chain);
    }
}

// Every bond to begin with (with the spring it was handed over with,
// bond_table.hpp); then a step of zero length has the broad phase report
// every overlapping pair, so that the first real step already sees them all,
// and the broken bonds apart are dropped.
void Box2dEngine::list_pairs() {
    std::vector<DiscPairList::Pair> bonds;
    for (std::size_t b = 0; b < world_.bonds.size(); ++b) {
        const auto bond = static_cast<std::int32_t>(b);
        bonds.push_back({world_.bonds.first(bond), world_.bonds.second(bond), bond, world_.bonds.shear_spring_N(bond)});
    }
    std::sort(bonds.begin(), bonds.end(),
              [](const auto& a, const auto& b) { return a.i != b.i ? a.i < b.i : a.j < b.j; });
    pairs_.reset(world_.discs.size(), std::move(bonds));
    broadphase_.watch(&pairs_);
    b2world_->Step(0.0f, 1, 1);
    refresh_pairs();
}

double& Box2dEngine::history(History& h) {
    if (h.step < world_.step - 1) h.es_N = 0.0;
    h.step = world_.step;
    return h.es_N;
}

std::int32_t Box2dEngine::bond_between(std::int32_t i, std::int32_t j) const {
    for (const std::int32_t b : bonds_of_disc_[i])
        if (world_.bonds.first(b) == std::min(i, j) && world_.bonds.second(b) == std::max(i, j)) return b;
    return -1;
}

void Box2dEngine::step() {
    const auto layer_start = std::chrono::steady_clock::now();
    const auto n = static_cast<std::ptrdiff_t>(world_.discs.size());
    clear_tool_loads(world_);
    outcomes_.resize(pairs_.size());
    std::size_t touching = 0;
    bool any_failed = false;
#pragma omp parallel
    {
        evaluate_pairs(touching, any_failed);
#pragma omp for schedule(static)
        for (std::ptrdiff_t k = 0; k < n; ++k) sum_pair_loads(static_cast<std::size_t>(k));
    }
    world_.touching_pairs = touching;
    if (any_failed) record_failures();
    add_rigid_contacts();
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t k = 0; k < n; ++k) apply_loads(static_cast<std::size_t>(k));
    steer_tools();
    bond_layer_time_s_ += seconds_since(layer_start);

    const auto box2d_start = std::chrono::steady_clock::now();
    b2world_->Step(static_cast<float>(dt_s_), 0, 0);  // no constraint to iterate: the bond layer gave every force
    box2d_time_s_ += seconds_since(box2d_start);

    const auto sync_start = std::chrono::steady_clock::now();
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t k = 0; k < n; ++k) sync_disc(static_cast<std::size_t>(k));
    refresh_pairs();
    advance_tools_and_clock(world_, dt_s_, false);
    bond_layer_time_s_ += seconds_since(sync_start);
}

// Each listed pair through the law (eqs. 1-10), from the positions at the
// start of the step, into its own slot; a bond that breaks is recorded after
// the loop, so that no thread reads a bond's state while another writes it.
// Called inside the parallel region.
void Box2dEngine::evaluate_pairs(std::size_t& touching, bool& any_failed) {
    const Discs& d = world_.discs;
    const std::int32_t *first = pairs_.first(), *second = pairs_.second(), *bond = pairs_.bond();
    double* es = pairs_.springs_N();
    const auto m = static_cast<std::ptrdiff_t>(pairs_.size());
    std::size_t touching_here = 0;
    bool failed_here = false;
#pragma omp for schedule(static) nowait
    for (std::ptrdiff_t p = 0; p < m; ++p) {
        bool intact = bond[p] >= 0 && world_.bonds.intact(bond[p]);
        ContactOutcome c;
        PairOutcome& o = outcomes_[static_cast<std::size_t>(p)];
        o.acts = evaluate_disc_pair(laws_.soil, d, first[p], second[p], intact, es[p], dt_s_, c);
        o.failed = o.acts ? c.force.failed : bonds::FailureMode::none;
        o.nx = c.frame.n.x, o.ny = c.frame.n.y;
        o.fn_N = c.force.fn_N, o.fs_N = c.force.fs_N;
        o.cn_Ns_per_m = c.force.cn_Ns_per_m, o.cs_Ns_per_m = c.force.cs_Ns_per_m;
        touching_here += o.acts && c.touching;
        failed_here |= o.failed != bonds::FailureMode::none;
    }
#pragma omp critical(box2d_pair_tally)
    {
        touching += touching_here;
        any_failed |= failed_here;
    }
#pragma omp barrier
}

// Disc k's body load, then its pairs in ascending order of the other disc.
void Box2dEngine::sum_pair_loads(std::size_t k) {
    const Discs& d = world_.discs;
    LoadSum& s = loads_.sum(k);
    s = LoadSum{};
    add_body_load(s, d.m_kg[k], d.inertia_kgm2[k], d.velocity(k), d.w_rad_per_s[k], scenario_.run.gravity_m_per_s2,
                  scenario_.run.global_damping_per_s);
    const double r = d.r_m[k];
    const auto add = [&](std::size_t p, bool second) {
        const PairOutcome& o = outcomes_[p];
        if (o.acts)
            bonds::add_pair_side(s, o.nx, o.ny, o.fn_N, o.fs_N, o.cn_Ns_per_m, o.cs_Ns_per_m, r, second,
                                 implicit_damping_);
    };
    const std::int32_t* as_second = pairs_.pairs_as_second();
    for (std::size_t e = pairs_.as_second_begin(k); e < pairs_.as_second_end(k); ++e)
        add(static_cast<std::size_t>(as_second[e]), true);
    for (std::size_t p = pairs_.as_first_begin(k); p < pairs_.as_first_end(k); ++p) add(p, false);
}

void Box2dEngine::record_failures() {
    for (std::size_t p = 0; p < outcomes_.size(); ++p)
        if (outcomes_[p].failed != bonds::FailureMode::none)
            world_.bonds.record_failure(pairs_.bond()[p], outcomes_[p].failed, world_.time_s);
}

// Walls and tools come from Box2D's contacts: the disc-wall and disc-tool
// pairs whose fat bounding boxes overlap, a superset of the touching ones;
// the law decides from the exact positions whether they touch. They are taken
// in the order of disc, then surface (walls before tools), not in Box2D's
// list order, which follows the broad phase's history: so the sums do not
// depend on when fat AABBs were refreshed, and a change of Box2D's length
// unit by a power of two gives the same bits.
void Box2dEngine::add_rigid_contacts() {
    rigid_contacts_.clear();
    std::size_t listed = 0;
    for (b2Contact* c = b2world_->GetContactList(); c; c = c->GetNext()) {
        ++listed;
        b2Fixture* fa = c->GetFixtureA();
        b2Fixture* fb = c->GetFixtureB();
        if (part_of(fa) != Part::disc) std::swap(fa, fb);
        if (part_of(fa) != Part::disc || part_of(fb) == Part::disc) continue;
        const auto surface = part_of(fb) == Part::wall ? index_of(fb) : kWallCount + index_of(fb);
        rigid_contacts_.push_back({static_cast<std::uint32_t>(index_of(fa)), static_cast<std::uint32_t>(surface)});
    }
    contacts_listed_ = listed;
    std::sort(rigid_contacts_.begin(), rigid_contacts_.end());
    // A disc touching several pieces of one tool has one contact (with the piece it overlaps most).
    rigid_contacts_.erase(std::unique(rigid_contacts_.begin(), rigid_contacts_.end()), rigid_contacts_.end());

    Discs& d = world_.discs;
    std::size_t tool_contacts = 0;
    for (const RigidContact& c : rigid_contacts_) {
        const std::size_t k = c.disc;
        if (c.surface < kWallCount) {
            const std::size_t w = c.surface;
            const SurfaceContact s = wall_surfaces(scenario_.bin, d.position(k))[w];
            double& es = history(wall_history_[w][k]);
            if (s.gap_m < d.r_m[k])
                loads_.add_rigid(laws_.wall, d, k, s, Vec2{}, es, dt_s_);
            else
                es = 0.0;
            continue;
        }
        const std::size_t t = c.surface - kWallCount;
        Tool& tool = world_.tools[t];
        double& es = history(tool_history_[t][k]);
        const std::optional<SurfaceContact> s = tool_surface(tool, d.position(k), d.r_m[k]);
        if (s) {
            loads_.add_tool_contact(laws_.tools[t], d, k, tool, *s, es, dt_s_);
            ++tool_contacts;
        } else {
            es = 0.0;
        }
    }
    world_.tool_contacts = tool_contacts;
}

// Box2D integrates v += dt F / m: the force that gives the shared implicit
// increment is m du / dt (and I dw / dt for the torque).
void Box2dEngine::apply_loads(std::size_t k) {
    Discs& d = world_.discs;
    if (keeps_disc_loads_) {
        const LoadSum& s = loads_.sum(k);
        d.fx_N[k] = s.fx_N, d.fy_N[k] = s.fy_N, d.torque_Nm[k] = s.torque_Nm;
    }
    if (d.prescribed[k]) return;  // no force: its velocity stays as prescribed
    const bonds::VelocityIncrement du = loads_.increment(d, k, dt_s_);
    const Vec2 force{d.m_kg[k] * du.dvx_m_per_s / dt_s_, d.m_kg[k] * du.dvy_m_per_s / dt_s_};
    disc_bodies_[k]->ApplyForceToCenter(scale_.force(force), false);
    disc_bodies_[k]->ApplyTorque(scale_.torque(d.inertia_kgm2[k] * du.dw_rad_per_s / dt_s_), false);
}

// Tools land exactly on their path at the end of the step.
void Box2dEngine::steer_tools() {
    for (std::size_t t = 0; t < world_.tools.size(); ++t) {
        const Vec2 target = motion_offset_m(world_.tools[t].settings.motion, world_.time_s + dt_s_);
        const Vec2 now = scale_.offset_m(tool_bodies_[t]->GetPosition());
        tool_bodies_[t]->SetLinearVelocity(scale_.offset((1.0 / dt_s_) * (target - now)));
    }
}

void Box2dEngine::sync_disc(std::size_t k) {
    Discs& d = world_.discs;
    const b2Body* body = disc_bodies_[k];
    const Vec2 p = scale_.position_m(body->GetPosition());
    const Vec2 v = scale_.offset_m(body->GetLinearVelocity());
    d.x_m[k] = p.x;
    d.y_m[k] = p.y;
    d.vx_m_per_s[k] = v.x;
    d.vy_m_per_s[k] = v.y;
    d.angle_rad[k] = body->GetAngle();
    d.w_rad_per_s[k] = body->GetAngularVelocity();
}

// After Box2D's step: a pair stays listed while its bond is intact or its fat
// AABBs overlap; the pairs the broad phase reported in the step join.
void Box2dEngine::refresh_pairs() {
    const std::int32_t *first = pairs_.first(), *second = pairs_.second(), *bond = pairs_.bond();
    const auto m = static_cast<std::ptrdiff_t>(pairs_.size());
    keep_pair_.resize(pairs_.size());
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t p = 0; p < m; ++p)
        keep_pair_[static_cast<std::size_t>(p)] =
            (bond[p] >= 0 && world_.bonds.intact(bond[p])) || broadphase_.overlap(first[p], second[p]);
    pairs_.update(keep_pair_, broadphase_.reported(),
                  [this](std::int32_t i, std::int32_t j) { return bond_between(i, j); });
    broadphase_.reported().clear();
}

void Box2dEngine::set_controls(const StepControls& controls) {
    const StepControls run = StepControls::of_run(scenario_);
    if (controls.gravity_m_per_s2 != run.gravity_m_per_s2 ||
        controls.global_damping_per_s != run.global_damping_per_s || controls.tools_frozen ||
        controls.uniform_friction_deg)
        throw std::logic_error("the box2d engine steps runs only: beds are prepared on the reference or plain engine");
}

std::vector<PairSpring> Box2dEngine::pair_springs() const {
    std::vector<PairSpring> springs;
    for (std::size_t p = 0; p < pairs_.size(); ++p)
        if (const double es = pairs_.springs_N()[p]; es != 0.0)
            springs.push_back({pairs_.first()[p], pairs_.second()[p], es});
    return springs;
}

// A bond no longer listed has separated: its spring is zero.
World Box2dEngine::take_world() {
    for (std::size_t b = 0; b < world_.bonds.size(); ++b)
        world_.bonds.set_shear_spring_N(static_cast<std::int32_t>(b), 0.0);
    for (std::size_t p = 0; p < pairs_.size(); ++p)
        if (const std::int32_t bond = pairs_.bond()[p]; bond >= 0)
            world_.bonds.set_shear_spring_N(bond, pairs_.springs_N()[p]);
    return std::move(world_);
}

nlohmann::json Box2dEngine::details() const {
    return {{"units_per_m", scale_.length_per_m},
            {"origin_y_m", scale_.origin_y_m},
            {"box2d_contacts_last_step", contacts_listed_},
            {"disc_pairs_listed", pairs_.size()},
            {"box2d_step_time_s", box2d_time_s_},
            {"bond_layer_time_s", bond_layer_time_s_},
            {"damping_scheme", implicit_damping_ ? "implicit_per_disc" : "explicit_paper"}};
}

}  // namespace soilbin::box2d
