// Tests of the HDF5 export of a sweep (quell/sweep/hdf5_export.hpp, docs/sweep-store.md). Second
// path: the CSV export of the same records (csv_table), every field of which must be the value
// read back from the HDF5 file with the HDF5 C API (an empty field NaN), in the same row order;
// the root attributes against the store identity written.
#include <gtest/gtest.h>
#include <hdf5.h>

#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "quell/base/error.hpp"
#include "quell/sweep/csv_export.hpp"
#include "quell/sweep/hdf5_export.hpp"
#include "quell_test/temp_dir.hpp"

namespace quell::sweep {
namespace {

StoreIdentity identity() {
  return {.case_file = "case.yaml",
          .case_hash = "0123456789abcdef",
          .grid = "model.zeta=0.01,0.02 × q3=0:30:60deg",
          .variables = {"model.zeta", "q3"},
          .points = 6};
}

// Points in the reverse of the export's order, arrays of uneven lengths, an infinite and a
// missing scalar, tracked kinds at some points, an error text with a comma and quotes.
std::vector<PointRecord> records() {
  std::vector<PointRecord> rs;
  for (std::int64_t k = 5; k >= 0; --k) {
    PointRecord r{.point = k, .swept = {0.01 * double(k / 3 + 1), 0.5235987755982988 * (k % 3)}};
    r.scalars[0] = 8;
    r.scalars[5] = k == 2 ? std::optional<double>() : 1.0 / double(k + 3);
    r.scalars[11] = std::numeric_limits<double>::infinity();
    r.arrays[0] = std::vector<double>(std::size_t(k % 3 + 1), 12.5 + double(k));
    if (k % 3 != 1) r.tracked_kinds = {"rigid", k == 0 ? "vertical" : "ball_screw"};
    if (k == 4) r.error = "controller: no stabilizing solution, \"care\" failed";
    rs.push_back(std::move(r));
  }
  return rs;
}

struct Dataset {
  std::vector<hsize_t> dims;
  std::vector<double> values;
};

Dataset read_doubles(hid_t file, const std::string& path) {
  const hid_t d = H5Dopen2(file, path.c_str(), H5P_DEFAULT);
  EXPECT_GE(d, 0) << path;
  const hid_t space = H5Dget_space(d);
  Dataset out{.dims = std::vector<hsize_t>(std::size_t(H5Sget_simple_extent_ndims(space)))};
  H5Sget_simple_extent_dims(space, out.dims.data(), nullptr);
  out.values.resize(std::size_t(H5Sget_simple_extent_npoints(space)));
  if (!out.values.empty()) {
    EXPECT_GE(H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.values.data()), 0);
  }
  H5Sclose(space);
  H5Dclose(d);
  return out;
}

std::vector<std::string> read_strings(hid_t file, const std::string& path) {
  const hid_t d = H5Dopen2(file, path.c_str(), H5P_DEFAULT);
  const hid_t type = H5Dget_type(d);
  const hid_t space = H5Dget_space(d);
  std::vector<char*> data(std::size_t(H5Sget_simple_extent_npoints(space)));
  EXPECT_GE(H5Dread(d, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data()), 0);
  const std::vector<std::string> out(data.begin(), data.end());
  H5Dvlen_reclaim(type, space, H5P_DEFAULT, data.data());
  H5Sclose(space);
  H5Tclose(type);
  H5Dclose(d);
  return out;
}

std::string read_text_attribute(hid_t file, const std::string& name) {
  const hid_t a = H5Aopen(file, name.c_str(), H5P_DEFAULT);
  const hid_t type = H5Aget_type(a);
  char* text = nullptr;
  EXPECT_GE(H5Aread(a, type, &text), 0) << name;
  std::string out = text != nullptr ? text : "";
  H5free_memory(text);
  H5Tclose(type);
  H5Aclose(a);
  return out;
}

std::vector<std::vector<std::string>> csv_fields(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> fields;
    std::string field;
    bool quoted = false;
    for (std::size_t i = 0; i < line.size(); ++i) {
      const char c = line[i];
      if (c == '"' && quoted && i + 1 < line.size() && line[i + 1] == '"') {
        field += '"';
        ++i;
      } else if (c == '"') {
        quoted = !quoted;
      } else if (c == ',' && !quoted) {
        fields.push_back(std::exchange(field, {}));
      } else {
        field += c;
      }
    }
    fields.push_back(field);
    rows.push_back(std::move(fields));
  }
  return rows;
}

// The HDF5 value of the CSV column `name` at row `row`.
double hdf5_value(hid_t file, const std::string& name, std::size_t row) {
  const std::size_t bracket = name.find('[');
  if (bracket == std::string::npos) {
    const bool swept = name == "model.zeta" || name == "q3";
    return read_doubles(file, (swept ? "/swept/" : "/scalars/") + name).values.at(row);
  }
  const Dataset array = read_doubles(file, "/arrays/" + name.substr(0, bracket));
  const std::size_t column = std::stoul(name.substr(bracket + 1)) - 1;
  return array.values.at(row * std::size_t(array.dims.at(1)) + column);
}

TEST(Hdf5Export, EveryCsvFieldIsTheDatasetValueReadBack) {
  const testing::TempDir dir;
  const auto path = dir / "out.h5";
  write_hdf5_export(path, identity(), records());
  const auto csv = csv_fields(csv_table(identity().variables, records()));
  ASSERT_EQ(csv.size(), 7u);  // header + 6 points
  const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(file, 0);
  const std::vector<std::string>& header = csv[0];
  for (std::size_t row = 0; row + 1 < csv.size(); ++row) {
    const std::vector<std::string>& fields = csv[row + 1];
    ASSERT_EQ(fields.size(), header.size());
    for (std::size_t c = 0; c + 1 < header.size(); ++c) {
      if (header[c].starts_with("tracked_kinds[")) {
        const std::vector<std::string> kinds = read_strings(file, "/tracked_kinds");
        const std::size_t i = std::stoul(header[c].substr(header[c].find('[') + 1)) - 1;
        EXPECT_EQ(kinds.at(row * (kinds.size() / 6) + i), fields[c]) << header[c] << " row " << row;
        continue;
      }
      const double v = hdf5_value(file, header[c], row);
      if (fields[c].empty())
        EXPECT_TRUE(std::isnan(v)) << header[c] << " row " << row;
      else
        EXPECT_EQ(v, std::stod(fields[c])) << header[c] << " row " << row;
    }
    EXPECT_EQ(read_strings(file, "/error").at(row), fields.back()) << row;
  }
  const Dataset point = read_doubles(file, "/point");  // int64, read as doubles
  EXPECT_EQ(point.values, (std::vector<double>{0, 1, 2, 3, 4, 5}));
  const Dataset hsv = read_doubles(file, "/arrays/hsv");  // no point has one: 6 × 0
  EXPECT_EQ(hsv.dims, (std::vector<hsize_t>{6, 0}));
  EXPECT_EQ(read_text_attribute(file, "format"), kHdf5ExportFormat);
  EXPECT_EQ(read_text_attribute(file, "grid"), identity().grid);
  EXPECT_EQ(read_text_attribute(file, "case_hash"), identity().case_hash);
  std::int64_t points = 0;
  const hid_t a = H5Aopen(file, "points", H5P_DEFAULT);
  EXPECT_GE(H5Aread(a, H5T_NATIVE_INT64, &points), 0);
  H5Aclose(a);
  EXPECT_EQ(points, 6);
  H5Fclose(file);
}

TEST(Hdf5Export, ARecordOfAnotherGridIsRefusedAndNothingWritten) {
  const testing::TempDir dir;
  std::vector<PointRecord> bad = records();
  bad[2].swept.pop_back();
  EXPECT_THROW(write_hdf5_export(dir / "out.h5", identity(), bad), InvalidArgument);
  EXPECT_FALSE(std::filesystem::exists(dir / "out.h5"));
}

}  // namespace
}  // namespace quell::sweep
