"""The shape the layout promises, checked on the source tree.

- Each C++ layer folder includes only the layers its CMake target declares below it
  (``ndacatch_layer(<layer> DEPS ...)`` in CMakeLists.txt, followed transitively), so the
  folders and the build graph cannot drift apart.
- No function of the library is over 80 lines, no binding function over 150 (lizard's count,
  first line to last).
"""

from __future__ import annotations

import re
from pathlib import Path

import lizard

ROOT = Path(__file__).resolve().parents[2]
LIBRARY_LIMIT, BINDING_LIMIT = 80, 150


def declared_layers() -> dict[str, set[str]]:
    """Layer -> the layers it may include: its DEPS in CMakeLists.txt, transitively."""
    text = (ROOT / "CMakeLists.txt").read_text()
    direct = {}
    for m in re.finditer(r"ndacatch_layer\((\w+)\s+DEPS\s+([^)]*?)(?:PRIVATE_DEPS|SYSTEM_INCLUDES|\))", text, re.S):
        direct[m.group(1)] = {d[len("ndacatch_"):] for d in m.group(2).split() if d.startswith("ndacatch_")}

    def closure(layer: str) -> set[str]:
        out = set()
        for d in direct[layer]:
            out |= {d} | closure(d)
        return out

    return {layer: closure(layer) | {layer} for layer in direct}


def test_every_layer_folder_is_a_declared_layer():
    layers = declared_layers()
    folders = {p.name for p in (ROOT / "cpp/src").iterdir() if p.is_dir()}
    headers = {p.name for p in (ROOT / "cpp/include/ndacatch").iterdir() if p.is_dir()}
    assert folders == set(layers), f"cpp/src folders {sorted(folders)} vs CMake layers {sorted(layers)}"
    assert headers <= set(layers), f"header folders without a layer: {sorted(headers - set(layers))}"
    for place in ("bindings", "tests/cpp"):
        mirrored = {p.name for p in (ROOT / place).iterdir() if p.is_dir()}
        assert mirrored <= set(layers), f"{place} folders without a layer: {sorted(mirrored - set(layers))}"
    assert not list((ROOT / "cpp/src").glob("*.cpp")), "sources outside a layer folder"
    assert not list((ROOT / "cpp/include/ndacatch").glob("*.hpp")), "headers outside a layer folder"


def test_layers_include_only_the_layers_below_them():
    layers = declared_layers()
    wrong = []
    for layer, allowed in layers.items():
        files = [*(ROOT / "cpp/src" / layer).glob("*.cpp"), *(ROOT / "cpp/include/ndacatch" / layer).glob("*.hpp")]
        for f in files:
            for used in re.findall(r'#include "ndacatch/(\w+)/', f.read_text()):
                if used not in allowed:
                    wrong.append(f"{f.relative_to(ROOT)} includes the {used} layer")
    assert not wrong, "\n".join(wrong)


def long_functions(paths, limit):
    found = []
    for path in paths:
        for fn in lizard.analyze_file(str(path)).function_list:
            if fn.length > limit:
                found.append(f"{path.relative_to(ROOT)}:{fn.start_line} {fn.name}: {fn.length} lines")
    return found


def test_no_library_function_over_80_lines():
    paths = [*ROOT.glob("cpp/**/*.[ch]pp"), *ROOT.glob("python/ndacatch/**/*.py"), *ROOT.glob("apps/*.cpp")]
    assert not (found := long_functions(paths, LIBRARY_LIMIT)), "\n".join(found)


def test_no_binding_function_over_150_lines():
    paths = [*ROOT.glob("bindings/**/*.[ch]pp")]
    assert not (found := long_functions(paths, BINDING_LIMIT)), "\n".join(found)
