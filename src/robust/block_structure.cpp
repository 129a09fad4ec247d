// Block structures in MATLAB's mussv notation ("n,m;n,0;-n,0"), parsed and checked against the
// size of M (Packard & Doyle, Automatica 29, 1993, §4: det(I − MΔ) with Δ block diagonal).
#include "quell/robust/block_structure.hpp"

#include <fmt/format.h>

#include <charconv>
#include <string>

#include "quell/base/error.hpp"
#include "quell/base/utf8.hpp"

namespace quell {
namespace {

std::string_view trimmed(std::string_view text) {
  const auto first = text.find_first_not_of(" \t");
  if (first == std::string_view::npos) return {};
  return text.substr(first, text.find_last_not_of(" \t") - first + 1);
}

bool parse_integer(std::string_view text, int& value) {
  text = trimmed(text);
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  return !text.empty() && error == std::errc{} && end == text.data() + text.size();
}

UncertaintyBlock parse_block(std::string_view row, std::size_t index, std::string_view text) {
  const auto comma = row.find(',');
  int r = 0, c = 0;
  require(comma != std::string_view::npos && parse_integer(row.substr(0, comma), r) &&
              parse_integer(row.substr(comma + 1), c),
          "block structure '{}': row {} is '{}', expected two integers 'n,m'", text, index,
          trimmed(row));
  require(r != 0, "block structure '{}': row {} '{}' has 0 rows (expected n ≠ 0)", text, index,
          trimmed(row));
  require(c >= 0, "block structure '{}': row {} '{}' has {} columns (expected m ≥ 0)", text, index,
          trimmed(row), c);
  require(r > 0 || c == 0,
          "block structure '{}': row {} '{}' is a real block with {} columns (a real block is "
          "'-n,0', a repeated real scalar)",
          text, index, trimmed(row), c);
  if (r < 0) return {.kind = BlockKind::repeated_real, .rows = -r, .cols = -r};
  if (c == 0) return {.kind = BlockKind::repeated_complex, .rows = r, .cols = r};
  return {.kind = BlockKind::full_complex, .rows = r, .cols = c};
}

}  // namespace

BlockStructure parse_block_structure(std::string_view text) {
  require(is_valid_utf8(text), "block structure '{}' is not UTF-8 text", valid_utf8(text));
  require(!trimmed(text).empty(),
          "block structure is empty (expected rows 'n,m' separated by ';')");
  BlockStructure blocks;
  std::size_t start = 0;
  while (true) {
    const auto end = text.find(';', start);
    blocks.push_back(parse_block(text.substr(start, end - start), blocks.size() + 1, text));
    if (end == std::string_view::npos) break;
    start = end + 1;
  }
  return blocks;
}

std::string to_string(const BlockStructure& blocks) {
  std::string text;
  for (const UncertaintyBlock& block : blocks) {
    if (!text.empty()) text += ';';
    switch (block.kind) {
      case BlockKind::full_complex:
        text += fmt::format("{},{}", block.rows, block.cols);
        break;
      case BlockKind::repeated_complex:
        text += fmt::format("{},0", block.rows);
        break;
      case BlockKind::repeated_real:
        text += fmt::format("-{},0", block.rows);
        break;
    }
  }
  return text;
}

Eigen::Index perturbation_rows(const BlockStructure& blocks) {
  Eigen::Index sum = 0;
  for (const UncertaintyBlock& block : blocks) sum += block.rows;
  return sum;
}

Eigen::Index perturbation_cols(const BlockStructure& blocks) {
  Eigen::Index sum = 0;
  for (const UncertaintyBlock& block : blocks) sum += block.cols;
  return sum;
}

bool has_real_blocks(const BlockStructure& blocks) {
  for (const UncertaintyBlock& block : blocks)
    if (block.kind == BlockKind::repeated_real) return true;
  return false;
}

void check_block_structure(const BlockStructure& blocks, Eigen::Index rows, Eigen::Index cols,
                           std::string_view what) {
  require(!blocks.empty(), "{}: the block structure is empty", what);
  for (const UncertaintyBlock& block : blocks)
    require(block.rows >= 1 && block.cols >= 1, "{}: the block structure '{}' has a block {}x{}",
            what, to_string(blocks), block.rows, block.cols);
  const Eigen::Index need_rows = perturbation_cols(blocks), need_cols = perturbation_rows(blocks);
  require(rows == need_rows && cols == need_cols,
          "{} is {}x{} but the block structure '{}' needs {}x{} (the sum of the blocks' columns "
          "× the sum of their rows)",
          what, rows, cols, to_string(blocks), need_rows, need_cols);
}

}  // namespace quell
