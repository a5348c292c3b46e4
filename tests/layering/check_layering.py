#!/usr/bin/env python3
"""Checks DESIGN.md's include rule: which folder of fastnav may include which.

Usage: check_layering.py [--rules] ROOT

Scans every C/C++ source and header under ROOT except tests (any folder named `tests`) and
build trees (top-level folders named build*), takes each `#include "..."` line (and each
`#include <...>` that names one of the tree's own headers) outside comments, finds the file it
names as the compiler would (beside the including file first, then in every `include/` folder
of the tree), and checks that the layer owning that file is one the including file's layer may
use (RULES below). Reports each broken rule as

    file:line: includes "name" (LAYER: path) -- LAYER may include only ...

and exits 1 when anything was found (after printing every hit), 0 when the tree is clean, 2 on
a usage error or when no source was found. A source in a folder no layer owns, and a quoted
include that names no file of the tree (or files of two layers), are reported too: the rule
must say where everything stands. --rules prints the rule table.
"""

from __future__ import annotations

import argparse
import os
import re
import sys

SOURCE_SUFFIXES = (".h", ".hh", ".hpp", ".hxx", ".ipp", ".inl", ".tpp", ".c", ".cc", ".cpp", ".cxx")

# The Pioneer codec: the files of hal/pioneer that the fastnav_pioneer_protocol library builds
# (framing, reader, SIP, SYNC2/CONFIG, commands, the robot table, the .p file reader, the SIP
# interpreter): pure code both sides of the link use. The rest of hal/pioneer is the client
# backend (session, PioneerBase, the option parsing), which nothing but targets may include.
_PIONEER_CODEC = tuple(
    [f"hal/pioneer/include/fastnav/pioneer/{h}.hpp"
     for h in ("commands", "odometry", "packet", "param_file", "robot_params", "robot_table", "sip")]
    + [f"hal/pioneer/src/{s}"
       for s in ("byte_cursor.hpp", "config_reply.cpp", "odometry.cpp", "packet.cpp", "packet_reader.cpp",
                 "param_file.cpp", "robot_table.cpp", "sip.cpp")])

# Layer -> the folders (or files) it owns. The longest matching prefix wins, so
# `app/navigator/` is the controller and the rest of `app/` the host tools.
LAYERS: dict[str, tuple[str, ...]] = {
    "core": ("core/",),
    "hal interfaces": ("hal/include/",),
    "pioneer codec": _PIONEER_CODEC,
    "pioneer client": ("hal/pioneer/",),
    "posix backend": ("hal/posix/",),
    "bridge backend": ("hal/bridge/",),
    "host link codec": ("hal/host_link/",),
    "mcu backend": ("hal/mcu/",),
    "sim model": ("host_sim/model/",),
    "sim backend": ("host_sim/backend/",),
    "controller": ("app/navigator/",),
    "firmware app": ("app/firmware/",),
    "app": ("app/",),
    "targets": ("targets/",),
}

ANYTHING = "anything"

# Layer -> (the layers it may include besides itself, why). DESIGN.md's rule, folder by folder.
RULES: dict[str, tuple[tuple[str, ...] | str, str]] = {
    "core": ((), "the static core includes nothing of ours"),
    "hal interfaces": (("core",), "the interfaces speak the core's types"),
    "pioneer codec": (("core", "hal interfaces"),
                      "pure code for both sides of the link and a bare-metal image: never the client"),
    "pioneer client": (("core", "hal interfaces", "pioneer codec"), "a backend: the interfaces, core, its own codec"),
    "posix backend": (("core", "hal interfaces"), "a backend: the interfaces and core"),
    "bridge backend": (("core", "hal interfaces", "pioneer codec"),
                       "a backend; it carries the Pioneer link, and its SipWatcher reads the SIPs in it "
                       "with the Pioneer codec (never the client)"),
    "host link codec": (("core", "hal interfaces"),
                        "pure code for both ends of the host link (fastnav mcu, the firmware): never a backend"),
    "mcu backend": (("core", "hal interfaces"),
                    "a backend: the microcontroller's clock, UART, watchdog and faults over the interfaces and core"),
    "sim model": (("core",), "the simulation model (world, kinematics, sonar casting) is core only"),
    "sim backend": (("core", "hal interfaces", "pioneer codec", "sim model"),
                    "the simulator's HAL side: the interfaces, the Pioneer codec (it speaks the robot's side), "
                    "its model"),
    "controller": (("core", "hal interfaces"),
                   "the controller is flashed: core and the interfaces, no host tool (maps, scenarios, ...)"),
    "firmware app": (("core", "hal interfaces", "controller", "host link codec"),
                     "the firmware's parts around the controller are flashed too: core, the interfaces, "
                     "the controller, the host link's codec"),
    "app": (("core", "hal interfaces", "controller", "host link codec"),
            "the host tools: core, the interfaces and the controller; never a backend or the simulator"),
    "targets": (ANYTHING, "the composition roots build the backends and hand them to the app"),
}

_INCLUDE_RE = re.compile(r'^[ \t]*#[ \t]*include[ \t]*(?:"([^"\n]+)"|<([^>\n]+)>)', re.M)
# Comments, and the string and character literals a comment marker may hide in.
_COMMENT_OR_LITERAL_RE = re.compile(r'//[^\n]*|/\*.*?\*/|"(?:\\.|[^"\\\n])*"|\'(?:\\.|[^\'\\\n])*\'', re.S)


def blank_comments(text: str) -> str:
    """`text` with every comment replaced by spaces (newlines kept, so line numbers stay)."""
    def repl(m: re.Match[str]) -> str:
        s = m.group(0)
        return "".join(c if c == "\n" else " " for c in s) if s[0] == "/" else s
    return _COMMENT_OR_LITERAL_RE.sub(repl, text)


def layer_of(rel: str) -> str | None:
    best, best_len = None, -1
    for layer, prefixes in LAYERS.items():
        for p in prefixes:
            if (rel == p or rel.startswith(p)) and len(p) > best_len:
                best, best_len = layer, len(p)
    return best


def is_test(rel: str) -> bool:
    return "tests" in rel.split("/")[:-1]


def walk_sources(root: str) -> tuple[list[str], list[str], list[str]]:
    """(every source outside build trees, as paths relative to root; every include/ folder;
    every folder), each folder with a trailing slash."""
    sources, include_dirs, dirs = [], [], []
    for dirpath, dirnames, filenames in os.walk(root):
        rel_dir = os.path.relpath(dirpath, root).replace(os.sep, "/")
        rel_dir = "" if rel_dir == "." else rel_dir + "/"
        dirnames[:] = sorted(d for d in dirnames
                             if not d.startswith(".") and not (rel_dir == "" and d.startswith("build")))
        if not is_test(rel_dir + "x"):  # a test's headers are no source's to include
            dirs.append(rel_dir)
            if os.path.basename(dirpath) == "include":
                include_dirs.append(rel_dir)
        sources += [rel_dir + f for f in sorted(filenames) if f.endswith(SOURCE_SUFFIXES)]
    return sources, include_dirs, dirs


def resolve(root: str, includer: str, name: str, quoted: bool, include_dirs: list[str], dirs: list[str]) -> list[str]:
    """The tree's files `name` may mean, as the compiler looks for them: beside the includer
    (quoted only), else in the include/ folders; a quoted name found in neither may come from a
    private include folder of the build (a module's src/), so then every folder that has it."""
    def under(folders: list[str]) -> list[str]:
        return [d + name for d in folders if os.path.isfile(os.path.join(root, d + name))]
    if quoted:
        beside = os.path.normpath(os.path.join(os.path.dirname(includer), name)).replace(os.sep, "/")
        if not beside.startswith("../") and os.path.isfile(os.path.join(root, beside)):
            return [beside]
    return under(include_dirs) or (under(dirs) if quoted else [])


def allowed(from_layer: str, to_layer: str) -> bool:
    may, _ = RULES[from_layer]
    return from_layer == to_layer or may == ANYTHING or to_layer in may


def describe(layer: str) -> str:
    may, why = RULES[layer]
    if may == ANYTHING:
        return f"{layer} may include anything ({why})"
    names = ", ".join((layer,) + tuple(may))
    return f"{layer} may include only {names} ({why})"


def check(root: str) -> tuple[list[str], int]:
    sources, include_dirs, dirs = walk_sources(root)
    checked = [s for s in sources if not is_test(s)]
    problems: list[str] = []
    for rel in checked:
        here = layer_of(rel)
        if here is None:
            problems.append(f"{rel}:1: no layer owns this folder -- add it to the rule table (check_layering.py)")
            continue
        with open(os.path.join(root, rel), encoding="utf-8", errors="replace") as f:
            text = blank_comments(f.read())
        for m in _INCLUDE_RE.finditer(text):
            line = text.count("\n", 0, m.start()) + 1
            quoted = m.group(1) is not None
            name = m.group(1) if quoted else m.group(2)
            shown = f'"{name}"' if quoted else f"<{name}>"
            found = resolve(root, rel, name, quoted, include_dirs, dirs)
            if not found:
                if quoted:
                    problems.append(f"{rel}:{line}: includes {shown}, which names no file of the tree")
                continue  # <...> of no header of ours: the system's or a library's
            if RULES[here][0] == ANYTHING:
                continue
            # Where the name may mean several files, each of them must be allowed: one report a line.
            for target in found:
                there = layer_of(target)
                if there is None:
                    problems.append(f"{rel}:{line}: includes {shown} ({target}) -- no layer owns that folder")
                    break
                if not allowed(here, there):
                    problems.append(f"{rel}:{line}: includes {shown} ({there}: {target}) -- {describe(here)}")
                    break
    return problems, len(checked)


def main(argv: list[str]) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("root", help="the tree to check (the repository's top folder)")
    parser.add_argument("--rules", action="store_true", help="print the rule table first")
    args = parser.parse_args(argv)
    if not os.path.isdir(args.root):
        print(f"check_layering: {args.root}: no such folder", file=sys.stderr)
        return 2
    if args.rules:
        for layer, prefixes in LAYERS.items():
            print(f"{layer:15} {', '.join(prefixes) if layer != 'pioneer codec' else 'hal/pioneer: the codec files'}")
            print(f"{'':15}   {describe(layer)}")
    problems, count = check(args.root)
    if count == 0:
        print(f"check_layering: no C/C++ source found under {args.root}", file=sys.stderr)
        return 2
    for p in problems:
        print(p)
    if problems:
        print(f"check_layering: {len(problems)} broken rule(s) in {count} file(s)", file=sys.stderr)
        return 1
    print(f"check_layering: {count} file(s) keep the layers")
    return 0


if __name__ == "__main__":
    try:
        sys.exit(main(sys.argv[1:]))
    except BrokenPipeError:
        sys.exit(1)
