#include "engines/box2d/box2d_engine.hpp"

#include <algorithm>
#include <chrono>
#include <stdexcept>

#include "geometry/rigid_surfaces.hpp"
#include "motion/motion.hpp"
#include "observers/wall_clock.hpp"
#include "scenario/derived.hpp"

namespace soilbin::box2d {

namespace {

// What a fixture stands for, packed into its user data.
enum class Part : std::uintptr_t { disc = 1, tool = 2, wall = 3 };

std::uintptr_t tag(Part part, std::size_t index) {
    return (static_cast<std::uintptr_t>(part) << 40) | static_cast<std::uintptr_t>(index);
}
Part part_of(b2Fixture* f) { return static_cast<Part>(f->GetUserData().pointer >> 40); }
std::size_t index_of(b2Fixture* f) { return f->GetUserData().pointer & ((std::uintptr_t{1} << 40) - 1); }

}  // namespace

// Box2D must not answer contacts itself: every touching contact is disabled
// before its solver sees it (the flag is set again on each update).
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
      loads_(scenario.contact.damping == DampingScheme::implicit_per_disc),
      listener_(std::make_unique<Listener>()) {
    start_tool_velocities(world_, dt_s_);

    const std::size_t n = world_.discs.size();
    bonds_of_disc_.assign(n, {});
    for (std::size_t b = 0; b < world_.bonds.size(); ++b) {
        bonds_of_disc_[world_.bonds.first(b)].push_back(static_cast<std::int32_t>(b));
        bonds_of_disc_[world_.bonds.second(b)].push_back(static_cast<std::int32_t>(b));
    }
    bond_history_.resize(world_.bonds.size());
    for (std::size_t b = 0; b < world_.bonds.size(); ++b)  // each bond's spring as handed over (bond_table.hpp)
        bond_history_[b] = History{world_.bonds.shear_spring_N(static_cast<std::int32_t>(b)), world_.step};
    bond_evaluated_step_.assign(world_.bonds.size(), -1);
    wall_history_.assign(kWallCount, std::vector<History>(n));
    tool_history_.assign(world_.tools.size(), std::vector<History>(n));
    tool_seen_step_.assign(world_.tools.size(), std::vector<std::int64_t>(n, -1));
    create_bodies();
}

Box2dEngine::~Box2dEngine() = default;

void Box2dEngine::create_bodies() {
    b2world_ = std::make_unique<b2World>(b2Vec2(0.0f, 0.0f));  // gravity comes with the bond layer's loads
    b2world_->SetAllowSleeping(false);                         // a sleeping body would drop the forces applied to it
    b2world_->SetContinuousPhysics(false);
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
    // A step of zero length only finds the contacts, so that the first real
    // step already sees every touching pair.
    b2world_->Step(0.0f, 1, 1);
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
    loads_.begin_step(world_.discs);
    clear_tool_loads(world_);
    loads_.add_body_loads(world_.discs, scenario_.run.gravity_m_per_s2, scenario_.run.global_damping_per_s);
    add_bond_loads();
    add_contact_loads();
    loads_.publish(world_.discs);
    apply_loads();
    bond_layer_time_s_ += seconds_since(layer_start);

    const auto box2d_start = std::chrono::steady_clock::now();
    b2world_->Step(static_cast<float>(dt_s_), 1, 1);
    box2d_time_s_ += seconds_since(box2d_start);

    sync_discs();
    advance_tools_and_clock(world_, dt_s_, false);
}

// Intact bonds come from the bond table, whether their discs touch or not:
// Box2D reports only touching pairs, and a bond in tension does not touch.
void Box2dEngine::add_bond_loads() {
    for (std::size_t b = 0; b < world_.bonds.size(); ++b) {
        if (!world_.bonds.intact(static_cast<std::int32_t>(b))) continue;
        bond_evaluated_step_[b] = world_.step;
        loads_.add_disc_pair(laws_.soil, world_.discs, world_.bonds, world_.bonds.first(b), world_.bonds.second(b),
                             static_cast<std::int32_t>(b), history(bond_history_[b]), world_.time_s, dt_s_);
    }
}

// Every other contact comes from Box2D's contact list: the pairs whose fat
// bounding boxes overlap at the current positions (found at the end of the
// previous step), a superset of the touching ones. The law decides from the
// exact positions whether they touch.
void Box2dEngine::add_contact_loads() {
    Discs& d = world_.discs;
    const auto n = static_cast<std::uint64_t>(d.size());
    std::size_t touching = 0, tool_contacts = 0, listed = 0;
    for (b2Contact* c = b2world_->GetContactList(); c; c = c->GetNext()) {
        ++listed;
        b2Fixture* fa = c->GetFixtureA();
        b2Fixture* fb = c->GetFixtureB();
        if (part_of(fa) != Part::disc) std::swap(fa, fb);
        if (part_of(fa) != Part::disc) continue;
        const std::size_t k = index_of(fa);
        switch (part_of(fb)) {
            case Part::disc: {
                auto i = static_cast<std::int32_t>(k), j = static_cast<std::int32_t>(index_of(fb));
                if (i > j) std::swap(i, j);
                const std::int32_t bond = bond_between(i, j);
                if (bond >= 0 && bond_evaluated_step_[bond] == world_.step) {
                    if (d.r_m[i] + d.r_m[j] > length(d.position(j) - d.position(i))) ++touching;
                    continue;  // done in the bond pass (also if it broke there this step)
                }
                History& h = bond >= 0 ? bond_history_[bond] : contact_history_[i * n + j];
                if (loads_.add_disc_pair(laws_.soil, d, world_.bonds, i, j, bond, history(h), world_.time_s, dt_s_))
                    ++touching;
                else if (bond < 0)
                    contact_history_.erase(i * n + j);
                break;
            }
            case Part::wall: {
                const std::size_t w = index_of(fb);
                const SurfaceContact s = wall_surfaces(scenario_.bin, d.position(k))[w];
                double& es = history(wall_history_[w][k]);
                if (s.gap_m < d.r_m[k])
                    loads_.add_rigid(laws_.wall, d, k, s, Vec2{}, es, dt_s_);
                else
                    es = 0.0;
                break;
            }
            case Part::tool: {
                const std::size_t t = index_of(fb);
                if (tool_seen_step_[t][k] == world_.step) break;  // one contact per disc and tool
                tool_seen_step_[t][k] = world_.step;
                Tool& tool = world_.tools[t];
                double& es = history(tool_history_[t][k]);
                const std::optional<SurfaceContact> s = tool_surface(tool, d.position(k), d.r_m[k]);
                if (s) {
                    loads_.add_tool_contact(laws_.tools[t], d, k, tool, *s, es, dt_s_);
                    ++tool_contacts;
                } else {
                    es = 0.0;
                }
                break;
            }
        }
    }
    world_.touching_pairs = touching;
    world_.tool_contacts = tool_contacts;
    contacts_listed_ = listed;
}

// Box2D integrates v += dt F / m: the force that gives the shared implicit
// increment is m du / dt (and I dw / dt for the torque).
void Box2dEngine::apply_loads() {
    const Discs& d = world_.discs;
    for (std::size_t k = 0; k < d.size(); ++k) {
        if (d.prescribed[k]) continue;  // no force: its velocity stays as prescribed
        const bonds::VelocityIncrement du = loads_.increment(d, k, dt_s_);
        const Vec2 force{d.m_kg[k] * du.dvx_m_per_s / dt_s_, d.m_kg[k] * du.dvy_m_per_s / dt_s_};
        disc_bodies_[k]->ApplyForceToCenter(scale_.force(force), false);
        disc_bodies_[k]->ApplyTorque(scale_.torque(d.inertia_kgm2[k] * du.dw_rad_per_s / dt_s_), false);
    }
    // Tools land exactly on their path at the end of the step.
    for (std::size_t t = 0; t < world_.tools.size(); ++t) {
        const Tool& tool = world_.tools[t];
        const Vec2 target = motion_offset_m(tool.settings.motion, world_.time_s + dt_s_);
        const Vec2 now = scale_.offset_m(tool_bodies_[t]->GetPosition());
        tool_bodies_[t]->SetLinearVelocity(scale_.offset((1.0 / dt_s_) * (target - now)));
    }
}

void Box2dEngine::sync_discs() {
    Discs& d = world_.discs;
    for (std::size_t k = 0; k < d.size(); ++k) {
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
}

void Box2dEngine::set_controls(const StepControls& controls) {
    const StepControls run = StepControls::of_run(scenario_);
    if (controls.gravity_m_per_s2 != run.gravity_m_per_s2 ||
        controls.global_damping_per_s != run.global_damping_per_s || controls.tools_frozen ||
        controls.uniform_friction_deg)
        throw std::logic_error("the box2d engine steps runs only: beds are prepared on the reference or plain engine");
}

// A history is live if it was advanced on the last step taken.
std::vector<PairSpring> Box2dEngine::pair_springs() const {
    const auto live = [&](const History& h) { return h.step >= world_.step - 1 && h.es_N != 0.0; };
    std::vector<PairSpring> springs;
    for (std::size_t b = 0; b < bond_history_.size(); ++b) {
        const auto bond = static_cast<std::int32_t>(b);
        if (live(bond_history_[b]))
            springs.push_back({world_.bonds.first(bond), world_.bonds.second(bond), bond_history_[b].es_N});
    }
    const auto n = static_cast<std::uint64_t>(world_.discs.size());
    for (const auto& [key, h] : contact_history_)
        if (live(h))
            springs.push_back({static_cast<std::int32_t>(key / n), static_cast<std::int32_t>(key % n), h.es_N});
    return springs;
}

World Box2dEngine::take_world() {
    for (std::size_t b = 0; b < bond_history_.size(); ++b) {
        const History& h = bond_history_[b];
        world_.bonds.set_shear_spring_N(static_cast<std::int32_t>(b), h.step >= world_.step - 1 ? h.es_N : 0.0);
    }
    return std::move(world_);
}

nlohmann::json Box2dEngine::details() const {
    return {{"units_per_m", scale_.length_per_m},
            {"origin_y_m", scale_.origin_y_m},
            {"box2d_contacts_last_step", contacts_listed_},
            {"box2d_step_time_s", box2d_time_s_},
            {"bond_layer_time_s", bond_layer_time_s_},
            {"damping_scheme",
             scenario_.contact.damping == DampingScheme::implicit_per_disc ? "implicit_per_disc" : "explicit_paper"}};
}

}  // namespace soilbin::box2d
