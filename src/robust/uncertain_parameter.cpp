// Uncertain real parameters (MATLAB ureal) and their checks (Zhou, Doyle & Glover 1996, §10.2).
#include "quell/robust/uncertain_parameter.hpp"

#include <cmath>
#include <utility>

#include "quell/base/error.hpp"

namespace quell {

UncertainParameter uncertain_range(std::string name, double nominal, double lower, double upper) {
  require(!name.empty(), "uncertain parameter: the name is empty");
  require(std::isfinite(nominal) && std::isfinite(lower) && std::isfinite(upper),
          "uncertain parameter '{}': nominal {}, range [{}, {}] (expected finite numbers)", name,
          nominal, lower, upper);
  require(lower < upper,
          "uncertain parameter '{}': the range [{}, {}] is {} (expected lower < upper)", name,
          lower, upper, lower == upper ? "empty" : "inverted");
  require(lower <= nominal && nominal <= upper,
          "uncertain parameter '{}': the nominal {} is outside its range [{}, {}]", name, nominal,
          lower, upper);
  return {.name = std::move(name), .nominal = nominal, .lower = lower, .upper = upper};
}

UncertainParameter uncertain_percent(std::string name, double nominal, double percent) {
  require(percent > 0.0, "uncertain parameter '{}': {} % (expected a percentage > 0)", name,
          percent);
  const double spread = std::abs(nominal) * percent / 100.0;
  return uncertain_range(std::move(name), nominal, nominal - spread, nominal + spread);
}

}  // namespace quell
