// Where an item was written in an input file: 1-based line and column (0 = unknown).
#pragma once

namespace quell {

struct SourceLocation {
  int line = 0;
  int column = 0;
};

}  // namespace quell
