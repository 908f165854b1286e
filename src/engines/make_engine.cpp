#include <stdexcept>
#include <string>

#include "engines/box2d/box2d_engine.hpp"
#include "engines/engine.hpp"
#include "engines/plain/plain_engine.hpp"
#include "engines/reference/reference_engine.hpp"

namespace soilbin {

std::unique_ptr<Engine> make_engine(std::string_view engine_name, const Scenario& scenario, World world) {
    if (engine_name == "reference") return std::make_unique<reference::ReferenceEngine>(scenario, std::move(world));
    if (engine_name == "plain") return std::make_unique<plain::PlainEngine>(scenario, std::move(world));
    if (engine_name == "box2d") return std::make_unique<box2d::Box2dEngine>(scenario, std::move(world));
    throw std::invalid_argument("unknown engine '" + std::string(engine_name) +
                                "' (expected reference, plain or box2d)");
}

}  // namespace soilbin
