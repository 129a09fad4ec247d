#!/usr/bin/env python3
"""Checks quell's #include lines against the module graph of docs/architecture.md.

The graph is the table of docs/architecture.md: one row per module, | `quell::NAME` | what |
depends on |, the dependencies a comma-separated list in which the names of other modules are the
edges (anything else, e.g. "Eigen", is an outside library). A new module is one new row.

Rules (each violation is one line FILE:LINE: message; exit status 1 if there is any):
  1. a file of module m (include/quell/m/, src/m/) includes "quell/n/..." only if n is m or a
     module m depends on, directly or through others;
  2. a public header (include/quell/m/) includes only public headers ("quell/...") and outside
     libraries (<...>), never a private header of src/;
  3. a private header of src/n/ is included only by src/n/ and the tests of n (tests/n/); apps/
     and bench/ use the public headers only;
  4. every module of src/ or include/quell/ has a row in the table, and every row names known
     modules;
  6. the tests' shared fixtures (the library tests/support, headers "quell_test/...") and bench/
     include, of the files under tests/, those of tests/support only (a fixture two test
     directories need moves there);
  5. with --cmake-graph FILE (lines "module: dep dep ...", written by the build from the
     quell_module() calls), the modules each CMake target links are exactly the table's.
"""
import argparse
import pathlib
import re
import sys

ROW = re.compile(r"^\|\s*`quell::(\w+)`\s*\|.*\|\s*([^|]*?)\s*\|\s*$")
INCLUDE = re.compile(r'^\s*#\s*include\s*"([^"]+)"')
SOURCE_SUFFIXES = {".cpp", ".hpp", ".h", ".c"}


def read_graph(architecture):
    """{module: set of modules it depends on}, from the table rows."""
    rows = {}
    for line in architecture.read_text(encoding="utf-8").splitlines():
        match = ROW.match(line)
        if match:
            words = [w.strip(" `") for w in match.group(2).split(",")]
            rows[match.group(1)] = [w for w in words if w]
    modules = set(rows)
    return {m: {w for w in words if w in modules} for m, words in rows.items()}


def closure(graph, module):
    seen, stack = set(), [module]
    while stack:
        for dep in graph.get(stack.pop(), ()):
            if dep not in seen:
                seen.add(dep)
                stack.append(dep)
    return seen


def source_files(directory):
    if not directory.is_dir():
        return []
    return sorted(p for p in directory.rglob("*") if p.suffix in SOURCE_SUFFIXES and p.is_file())


def includes(path):
    for number, line in enumerate(path.read_text(encoding="utf-8", errors="replace").splitlines(), 1):
        match = INCLUDE.match(line)
        if match:
            yield number, match.group(1)


def private_owner(root, path, name):
    """The module whose src/ holds the quoted include `name` seen from `path`, or None."""
    beside = path.parent / name
    if beside.is_file():
        candidate = beside.resolve()
    elif (root / "src" / name).is_file():
        candidate = (root / "src" / name).resolve()
    else:
        return None
    try:
        relative = candidate.relative_to((root / "src").resolve())
    except ValueError:
        return None
    return relative.parts[0] if len(relative.parts) > 1 else None


def test_file(root, path, name):
    """The file under tests/ that the quoted include `name` seen from `path` names, or None
    (include directories of the tests: the file's own, tests/ and tests/support/)."""
    tests = (root / "tests").resolve()
    for candidate in (path.parent / name, root / "tests" / name, root / "tests" / "support" / name):
        if candidate.is_file():
            resolved = candidate.resolve()
            try:
                return resolved.relative_to(tests)
            except ValueError:
                return None
    return None


def check(root, cmake_graph=None):
    errors = []
    architecture = root / "docs" / "architecture.md"
    graph = read_graph(architecture)
    if not graph:
        return [f"{architecture}: no module table (rows | `quell::NAME` | what | depends on |)"]

    present = {p.name for p in (root / "src").iterdir() if p.is_dir()} if (root / "src").is_dir() else set()
    present |= {p.name for p in (root / "include" / "quell").iterdir() if p.is_dir()} \
        if (root / "include" / "quell").is_dir() else set()
    for module in sorted(present - set(graph)):
        errors.append(f"{architecture}: module {module} (src/{module} or include/quell/{module}) "
                      f"has no row in the module table")

    def report(path, line, message):
        errors.append(f"{path.relative_to(root)}:{line}: {message}")

    for module in sorted(present & set(graph)):
        allowed = {module} | closure(graph, module)
        public = source_files(root / "include" / "quell" / module)
        private = source_files(root / "src" / module)
        for path in public + private:
            for line, name in includes(path):
                parts = name.split("/")
                if parts[0] == "quell" and len(parts) > 2:
                    if parts[1] not in allowed:
                        report(path, line, f'module {module} includes "{name}", but {module} does '
                               f'not depend on {parts[1]} (docs/architecture.md: {module} depends '
                               f'on {", ".join(sorted(graph[module])) or "no module"})')
                    continue
                if path in public:
                    report(path, line, f'public header of {module} includes the private "{name}"; '
                           f"a public header includes public headers only")
                    continue
                owner = private_owner(root, path, name)
                if owner is not None and owner != module:
                    report(path, line, f'module {module} includes "{name}", a private header of '
                           f"{owner}: make it a public header of {owner} or move it")

    for top in ("tests", "apps", "bench"):
        for path in source_files(root / top):
            relative = path.relative_to(root / top)
            user = relative.parts[0] if top == "tests" and len(relative.parts) > 1 else None
            for line, name in includes(path):
                owner = private_owner(root, path, name)
                if owner is not None and owner != user:
                    report(path, line, f'"{name}" is a private header of {owner}; only src/{owner} '
                           f"and tests/{owner} may include it")
                    continue
                if top == "bench" or user == "support":
                    fixture = test_file(root, path, name)
                    if fixture is not None and fixture.parts[0] != "support":
                        report(path, line, f'"{name}" is tests/{fixture.as_posix()}; the test '
                               f"support library and bench/ include tests/support's fixtures only "
                               f"(move it to tests/support/quell_test/)")

    if cmake_graph is not None:
        for line in cmake_graph.read_text(encoding="utf-8").splitlines():
            if ":" not in line:
                continue
            module, deps = line.split(":", 1)
            module = module.strip()
            linked = {d for d in deps.split() if d != module}
            documented = graph.get(module)
            if documented is None:
                errors.append(f"{cmake_graph}: CMake target quell::{module} has no row in "
                              f"docs/architecture.md")
            elif linked != documented:
                errors.append(f"{cmake_graph}: quell::{module} links {sorted(linked)} but "
                              f"docs/architecture.md says it depends on {sorted(documented)}")
    return errors


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--root", type=pathlib.Path, default=pathlib.Path(__file__).parent.parent)
    parser.add_argument("--cmake-graph", type=pathlib.Path)
    args = parser.parse_args()
    errors = check(args.root.resolve(), args.cmake_graph)
    for error in errors:
        print(error)
    if errors:
        print(f"check_layering: {len(errors)} include(s) cross the module graph", file=sys.stderr)
    return 1 if errors else 0


if __name__ == "__main__":
    sys.exit(main())
