#!/usr/bin/env python3
"""Tests of scripts/check_layering.py on small trees written here, each with a known violation
(the oracle: the tree is built to break exactly one rule) and one without any."""
import pathlib
import subprocess
import sys
import tempfile
import unittest

SCRIPT = pathlib.Path(__file__).resolve().parents[2] / "scripts" / "check_layering.py"

# Three modules: lower <- middle <- upper; lower has a private header.
ARCHITECTURE = """# Architecture

| target | what | depends on |
|---|---|---|
| `quell::lower` | the bottom | Eigen |
| `quell::middle` | in between | lower, fmt |
| `quell::upper` | the top | middle |
"""

CLEAN = {
    "docs/architecture.md": ARCHITECTURE,
    "include/quell/lower/lower.hpp": "#pragma once\n#include <vector>\n",
    "include/quell/middle/middle.hpp": '#pragma once\n#include "quell/lower/lower.hpp"\n',
    "include/quell/upper/upper.hpp": '#pragma once\n#include "quell/middle/middle.hpp"\n',
    "src/lower/detail.hpp": "#pragma once\n",
    "src/lower/lower.cpp": '#include "detail.hpp"\n#include "lower/detail.hpp"\n',
    # upper may include lower: through middle, upper depends on it.
    "src/upper/upper.cpp": '#include "quell/lower/lower.hpp"\n#include "quell/upper/upper.hpp"\n',
    "tests/lower/test_lower.cpp": '#include "lower/detail.hpp"\n',
    "apps/tool/main.cpp": '#include "quell/upper/upper.hpp"\n',
    # The shared test fixtures, used by a test and a benchmark; a test's own helper beside it.
    "tests/support/quell_test/fixture.hpp": '#pragma once\n#include "quell/upper/upper.hpp"\n',
    "tests/support/fixture.cpp": '#include "quell_test/fixture.hpp"\n',
    "tests/lower/helper.hpp": "#pragma once\n",
    "tests/upper/test_upper.cpp": '#include "quell_test/fixture.hpp"\n',
    "bench/bench_upper.cpp": '#include "quell_test/fixture.hpp"\n#include "median.hpp"\n',
    "bench/median.hpp": "#pragma once\n",
}


def run(files, cmake_graph=None):
    with tempfile.TemporaryDirectory() as directory:
        root = pathlib.Path(directory)
        for name, text in files.items():
            (root / name).parent.mkdir(parents=True, exist_ok=True)
            (root / name).write_text(text, encoding="utf-8")
        command = [sys.executable, str(SCRIPT), "--root", str(root)]
        if cmake_graph is not None:
            (root / "module_graph.txt").write_text(cmake_graph, encoding="utf-8")
            command += ["--cmake-graph", str(root / "module_graph.txt")]
        result = subprocess.run(command, capture_output=True, text=True, check=False)
        return result.returncode, result.stdout


def with_file(name, text):
    files = dict(CLEAN)
    files[name] = text
    return files


class CheckLayering(unittest.TestCase):
    def assert_one_violation(self, files, *fragments, cmake_graph=None):
        status, output = run(files, cmake_graph)
        self.assertEqual(status, 1, output)
        self.assertEqual(len(output.splitlines()), 1, output)
        for fragment in fragments:
            self.assertIn(fragment, output)

    def test_clean_tree_passes(self):
        self.assertEqual(run(CLEAN, "lower: \nmiddle: lower\nupper: middle\n"), (0, ""))

    def test_private_header_of_another_module_fails(self):
        self.assert_one_violation(
            with_file("src/upper/upper.cpp", '#include "lower/detail.hpp"\n'),
            "src/upper/upper.cpp:1:", '"lower/detail.hpp", a private header of lower')

    def test_public_include_against_the_graph_fails(self):
        self.assert_one_violation(
            with_file("include/quell/lower/lower.hpp", '#pragma once\n#include "quell/upper/upper.hpp"\n'),
            "include/quell/lower/lower.hpp:2:", "lower does not depend on upper")

    def test_public_header_including_a_private_header_fails(self):
        self.assert_one_violation(
            with_file("include/quell/lower/lower.hpp", '#include "lower/detail.hpp"\n'),
            "include/quell/lower/lower.hpp:1:", "public header of lower includes the private")

    def test_private_header_in_another_modules_tests_fails(self):
        self.assert_one_violation(
            with_file("tests/upper/test_upper.cpp", '#include "lower/detail.hpp"\n'),
            "tests/upper/test_upper.cpp:1:", "private header of lower")

    def test_private_header_in_the_cli_fails(self):
        self.assert_one_violation(with_file("apps/tool/main.cpp", '#include "lower/detail.hpp"\n'),
                                  "apps/tool/main.cpp:1:", "private header of lower")

    def test_test_support_including_a_tests_helper_fails(self):
        self.assert_one_violation(
            with_file("tests/support/fixture.cpp", '#include "lower/helper.hpp"\n'),
            "tests/support/fixture.cpp:1:", '"lower/helper.hpp" is tests/lower/helper.hpp')

    def test_bench_including_a_tests_helper_fails(self):
        self.assert_one_violation(
            with_file("bench/bench_upper.cpp", '#include "../tests/lower/helper.hpp"\n'),
            "bench/bench_upper.cpp:1:", "tests/support's fixtures only")

    def test_undocumented_module_fails(self):
        self.assert_one_violation(with_file("src/extra/extra.cpp", "\n"),
                                  "module extra", "has no row in the module table")

    def test_cmake_link_not_in_the_table_fails(self):
        self.assert_one_violation(CLEAN, "quell::upper links ['lower', 'middle']",
                                  cmake_graph="lower: \nmiddle: lower\nupper: middle lower\n")

    def test_new_module_is_one_table_row(self):
        files = with_file("src/top/top.cpp", '#include "quell/upper/upper.hpp"\n')
        files["docs/architecture.md"] = ARCHITECTURE + "| `quell::top` | new | upper |\n"
        self.assertEqual(run(files), (0, ""))


if __name__ == "__main__":
    unittest.main()
