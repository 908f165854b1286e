#include <stdexcept>
#include <string>

#include "engines/engine.hpp"
#include "engines/reference/reference_engine.hpp"

namespace soilbin {

std::unique_ptr<Engine> make_engine(std::string_view engine_name, const Scenario& scenario, World world) {
    if (engine_name == "reference") return std::make_unique<reference::ReferenceEngine>(scenario, std::move(world));
    if (engine_name == "box2d")
        throw std::invalid_argument("the box2d engine is not built yet; use --engine reference");
    throw std::invalid_argument("unknown engine '" + std::string(engine_name) + "' (expected reference or box2d)");
}

}  // namespace soilbin
