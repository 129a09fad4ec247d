// Named points and DOF addresses of a structure (`tip`, `link1@L/6`, `joint2:rz`) and the mesh
// of a link (uniform, split where a station must be a node).
#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>

#include "quell/base/error.hpp"
#include "quell/fem/structure.hpp"
#include "quell/yaml/nearest_name.hpp"

namespace quell::fem {
namespace {

double parse_number(std::string_view text, std::string_view what) {
  double value = 0.0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  require(ec == std::errc() && end == text.data() + text.size() && std::isfinite(value),
          "{}: expected a number, found '{}'", what, text);
  return value;
}

// STATION: 0, L, L/n, kL/n, xL (fractions) or a distance in metres.
double parse_station(std::string_view station, double length, std::string_view point) {
  const std::size_t l = station.find('L');
  double fraction = 0.0;
  if (l == std::string_view::npos) {
    fraction = parse_number(station, point) / length;
  } else {
    const std::string_view before = station.substr(0, l);
    const std::string_view after = station.substr(l + 1);
    const double factor = before.empty() ? 1.0 : parse_number(before, point);
    double divisor = 1.0;
    if (!after.empty()) {
      require(after[0] == '/', "{}: expected a station like L/6 or 2L/3, found '{}'", point,
              station);
      divisor = parse_number(after.substr(1), point);
      require(divisor != 0.0, "{}: division by zero in station '{}'", point, station);
    }
    fraction = factor / divisor;
  }
  require(fraction >= -kStationTolerance && fraction <= 1.0 + kStationTolerance,
          "{}: station '{}' is outside the link (fraction {} of its length)", point, station,
          fraction);
  return std::clamp(fraction, 0.0, 1.0);
}

std::vector<std::string> point_names(const Structure& s) {
  std::vector<std::string> names;
  for (const Node& n : s.nodes) names.push_back(n.name);
  for (const Joint& j : s.joints) names.push_back(j.name);
  for (const NamedPoint& p : s.points) names.push_back(p.name);
  return names;
}

template <class Items>
int find_name(const Items& items, std::string_view name) {
  const auto it =
      std::find_if(items.begin(), items.end(), [&](const auto& item) { return item.name == name; });
  return it == items.end() ? -1 : int(it - items.begin());
}

}  // namespace

PointRef parse_point(const Structure& s, std::string_view text) {
  const std::size_t at = text.find('@');
  if (at != std::string_view::npos) {
    const std::string_view link_name = text.substr(0, at);
    const int link = find_name(s.links, link_name);
    if (link < 0) {
      std::vector<std::string> names;
      for (const Link& l : s.links) names.push_back(l.name);
      throw InvalidArgument(fmt::format("point '{}': unknown link '{}'{}", text, link_name,
                                        suggestion(link_name, names)));
    }
    const Link& L = s.links[std::size_t(link)];
    const double length =
        (s.nodes[std::size_t(L.to)].position - s.nodes[std::size_t(L.from)].position).norm();
    const double fraction = parse_station(text.substr(at + 1), length, text);
    if (fraction == 0.0 || fraction == 1.0)
      return {fraction == 0.0 ? L.from : L.to, link, fraction};
    return {-1, link, fraction};
  }
  if (const int node = find_name(s.nodes, text); node >= 0) return {node, -1, 0.0};
  if (const int joint = find_name(s.joints, text); joint >= 0)
    return {s.joints[std::size_t(joint)].node, -1, 0.0};
  if (const int point = find_name(s.points, text); point >= 0)
    return s.points[std::size_t(point)].at;
  throw InvalidArgument(
      fmt::format("unknown point '{}'{}", text, suggestion(text, point_names(s))));
}

std::string_view component_name(Component c) {
  static constexpr std::array<std::string_view, 6> names{"ux", "uy", "uz", "rx", "ry", "rz"};
  return names[std::size_t(c)];
}

std::vector<Component> node_components(Dimension d) {
  if (d == Dimension::plane) return {Component::ux, Component::uy, Component::rz};
  return {Component::ux, Component::uy, Component::uz, Component::rx, Component::ry, Component::rz};
}

DofAddress parse_dof_address(const Structure& s, std::string_view text) {
  const std::size_t colon = text.rfind(':');
  require(colon != std::string_view::npos,
          "DOF address '{}': expected POINT:COMPONENT, e.g. tip:uy", text);
  const std::string_view component = text.substr(colon + 1);
  std::vector<std::string> valid;
  for (Component c : node_components(s.dimension)) {
    if (component_name(c) == component) return {parse_point(s, text.substr(0, colon)), c};
    valid.emplace_back(component_name(c));
  }
  throw InvalidArgument(fmt::format("DOF address '{}': unknown component '{}'{}", text, component,
                                    suggestion(component, valid)));
}

std::vector<double> link_mesh(const Link& link) {
  const int n = link.elements;
  const bool uniform = std::all_of(link.stations.begin(), link.stations.end(), [&](double f) {
    return std::abs(f * n - std::round(f * n)) <= kStationTolerance * n;
  });
  std::vector<double> mesh;
  if (uniform) {
    for (int i = 0; i <= n; ++i) mesh.push_back(double(i) / n);
    return mesh;
  }
  // Split at the stations; each segment gets its share of the n elements (at least one).
  std::vector<double> breaks{0.0};
  for (double f : link.stations)
    if (f - breaks.back() > kStationTolerance && 1.0 - f > kStationTolerance) breaks.push_back(f);
  breaks.push_back(1.0);
  mesh.push_back(0.0);
  for (std::size_t k = 1; k < breaks.size(); ++k) {
    const double a = breaks[k - 1], b = breaks[k];
    const int m = std::max(1, int(std::lround((b - a) * n)));
    for (int i = 1; i <= m; ++i) mesh.push_back(a + (b - a) * i / m);
  }
  return mesh;
}

}  // namespace quell::fem
