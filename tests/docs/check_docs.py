#!/usr/bin/env python3
"""Docs that cannot drift (issue 22): README.md and docs/*.md against the code.

  check_docs.py config   --source DIR --config-keys BIN
      docs/configuration.md's tables (each after a `<!-- config-table: FILE -->` line) list
      exactly the keys that the loaders ask for, with the loaders' type, default and range.
      BIN (tests/docs/config_keys) reads every shipped scenario's files as the processes do.
  check_docs.py topics   --source DIR
      docs/processes-and-topics.md's table (after `<!-- topic-table -->`) lists exactly the topics of
      common/topics.h's kTopicTable, each with its IDL type (idl/TYPE.idl defines it) and its
      QoS (latched or loop); every topic or IDL type named anywhere in README.md or docs/ exists.
  check_docs.py commands --source DIR --bin DIR [--only FILE]
      every ```sh or ```bash block of README.md and docs/*.md runs and exits 0 (from the source
      folder, build/bin/ meaning --bin), unless the line before it is
      `<!-- not-run: REASON -->`, with the reason.

Each prints what differs, naming the file and line, and exits 1 if anything does.
"""
import argparse
import glob
import os
import re
import subprocess
import sys
import time

errors = []


def error(where, what):
    errors.append(f"{where}: {what}")


def doc_files(source):
    files = [os.path.join(source, "README.md")]
    files += sorted(glob.glob(os.path.join(source, "docs", "*.md")))
    return [f for f in files if os.path.exists(f)]


def rel(source, path):
    return os.path.relpath(path, source)


def cells(line):
    return [c.strip() for c in line.strip().strip("|").split("|")]


def unquote(text):
    text = text.strip()
    if text in ("", "—", "–", "-"):
        return ""
    if len(text) >= 2 and text[0] == "`" and text[-1] == "`":
        return text[1:-1]
    return text


def tables_after(path, marker):
    """{argument: [(line number, cells)]} for every table after a `<!-- MARKER: ARG -->` line."""
    out = {}
    lines = open(path, encoding="utf-8").read().split("\n")
    pattern = re.compile(r"<!--\s*" + re.escape(marker) + r"(?::\s*(\S+))?\s*-->")
    i = 0
    while i < len(lines):
        m = pattern.search(lines[i])
        i += 1
        if not m:
            continue
        arg = m.group(1) or ""
        while i < len(lines) and not lines[i].startswith("|"):
            i += 1
        rows = []
        header = True
        while i < len(lines) and lines[i].startswith("|"):
            c = cells(lines[i])
            if header:
                header = False
            elif not all(re.fullmatch(r":?-+:?", x) for x in c):
                rows.append((i + 1, c))
            i += 1
        out.setdefault(arg, []).extend(rows)
    return out


# ---- config ---------------------------------------------------------------------------------

def check_config(source, config_keys):
    scenarios = sorted(d for d in glob.glob(os.path.join(source, "config", "*")) if os.path.isdir(d))
    # Keys that no shipped scenario reads (preset custom, scheduled events, per-thruster dynamics,
    # the seabed).
    # config-fixture-*: the same, for keys that exclude each other (a flat seabed's, a grid's).
    scenarios += sorted(glob.glob(os.path.join(source, "tests", "docs", "config-fixture*")))
    run = subprocess.run([config_keys] + scenarios, capture_output=True, text=True)
    if run.returncode != 0:
        error(config_keys, "could not read the shipped scenarios:\n" + run.stderr)
        return
    asked = {}  # (file, key) -> (type, default, range)
    for line in run.stdout.splitlines():
        file, key, type_, default, range_ = (line.split("\t") + [""] * 5)[:5]
        asked[(file, key)] = (type_, default, range_)

    page = os.path.join(source, "docs", "configuration.md")
    if not os.path.exists(page):
        error("docs/configuration.md", "missing")
        return
    tables = tables_after(page, "config-table")
    if not tables:
        error("docs/configuration.md", "no `<!-- config-table: FILE -->` table")
    listed = {}  # (file, key) -> (line, type, default, range)
    for file, rows in tables.items():
        for line, c in rows:
            if len(c) < 4:
                error(f"docs/configuration.md:{line}", "a key's row needs key | type | default | range")
                continue
            key = unquote(c[0])
            if (file, key) in listed:
                error(f"docs/configuration.md:{line}", f"{file}: '{key}' is listed twice")
            listed[(file, key)] = (line, c[1].strip(), unquote(c[2]), unquote(c[3]))

    common = {key for (file, key) in listed if file == "common"}
    used_common = set()
    for (file, key), (type_, default, range_) in sorted(asked.items()):
        entry = ("common", key) if key in common else (file, key)
        if key in common:
            used_common.add(key)
        if entry not in listed:
            error("docs/configuration.md",
                  f"{file}: key '{key}' ({type_}, default {default}) is read by the loaders "
                  f"but not listed")
            continue
        line, ltype, ldefault, lrange = listed[entry]
        where = f"docs/configuration.md:{line}"
        if ltype != type_:
            error(where, f"{file}: '{key}': type '{ltype}' listed, the loader reads '{type_}'")
        if " | " in default:
            # Asked with different defaults in different places (a default taken from another
            # key): the reference says so rather than list them.
            if not ldefault.startswith("varies"):
                error(where, f"{file}: '{key}': the loaders' default varies ({default}): "
                             f"write 'varies: …'")
        elif ldefault != default:
            error(where, f"{file}: '{key}': default '{ldefault}' listed, the loader's is '{default}'")
        if lrange != range_:
            error(where, f"{file}: '{key}': range '{lrange}' listed, the loader checks '{range_}'")
    for (file, key), (line, *_rest) in sorted(listed.items()):
        if file == "common":
            if key not in used_common:
                error(f"docs/configuration.md:{line}", f"common key '{key}': no loader reads it")
        elif (file, key) not in asked:
            error(f"docs/configuration.md:{line}", f"{file}: '{key}' is listed but no loader reads it")
    print(f"config: {len(asked)} keys read by the loaders, {len(listed)} rows in "
          f"docs/configuration.md")


# ---- topics ---------------------------------------------------------------------------------

NOT_TOPICS = {
    # docs/security.md: a name that the grant of thrust_cmd must not cover.
    "rovsim/thrust_cmd_raw",
    # docs/security.md: the grant patterns, T standing for a topic's last part (and K for a
    # vehicle's id, secure-setup --vehicles).
    "rovsim/T",
    "rovsim/rovK/T",
}


def foxglove_channels(source):
    """The channels rov_foxglove adds of its own (wire("rovsim/scene") …, and the one for all
    vehicles, wire_topic_name("rovsim/seabed", …)): not DDS topics."""
    path = os.path.join(source, "foxglove", "foxglove_node.cpp")
    if not os.path.exists(path):
        return set()
    return set(re.findall(r'wire(?:_topic_name)?\("(rovsim/[^"]+)"',
                          open(path, encoding="utf-8").read()))


def code_topics(source):
    text = open(os.path.join(source, "common", "topics.h"), encoding="utf-8").read()
    names = dict(re.findall(r'constexpr const char\* (k\w+) = "([^"]+)";', text))
    table = re.findall(r'\{topics::(k\w+), "(\w+)", (true|false)\}', text)
    out = {}
    for constant, type_name, latched in table:
        if constant not in names:
            error("common/topics.h", f"kTopicTable names {constant}, which is not defined")
            continue
        out[names[constant]] = (type_name, latched == "true")
    if not out:
        error("common/topics.h", "kTopicTable not found (has its layout changed?)")
    return out


def idl_types(source):
    types = set()
    for path in glob.glob(os.path.join(source, "idl", "*.idl")):
        text = open(path, encoding="utf-8").read()
        if not re.search(r"module\s+rovsim\s*\{\s*module\s+msg\s*\{", text):
            continue
        types.update(re.findall(r"struct\s+(\w+)", text))
    return types


def check_topics(source):
    topics = code_topics(source)
    idl = idl_types(source)
    for name, (type_name, _) in topics.items():
        if not os.path.exists(os.path.join(source, "idl", type_name + ".idl")):
            error("common/topics.h", f"{name}: idl/{type_name}.idl does not exist")
        elif type_name not in idl:
            error(f"idl/{type_name}.idl", f"defines no struct rovsim::msg::{type_name}")

    page = os.path.join(source, "docs", "processes-and-topics.md")
    tables = tables_after(page, "topic-table") if os.path.exists(page) else {}
    rows = tables.get("", [])
    if not rows:
        error("docs/processes-and-topics.md", "no table after `<!-- topic-table -->`")
    shown = {}
    for line, c in rows:
        where = f"docs/processes-and-topics.md:{line}"
        if len(c) < 5:
            error(where, "a topic's row needs topic | type | publisher → subscribers | rate | QoS")
            continue
        name = unquote(c[0])
        m = re.match(r"`rovsim::msg::(\w+)`", c[1])
        type_name = m.group(1) if m else c[1]
        qos = c[4].strip().lower()
        shown[name] = line
        if name not in topics:
            error(where, f"'{name}' is not in common/topics.h's kTopicTable")
            continue
        want_type, latched = topics[name]
        if type_name != want_type:
            error(where, f"{name}: type '{type_name}' shown, the code has rovsim::msg::{want_type}")
        want_qos = "latched" if latched else "loop"
        if qos != want_qos:
            error(where, f"{name}: QoS '{qos}' shown, the code has {want_qos}")
    for name in topics:
        if name not in shown:
            error("docs/processes-and-topics.md", f"topic '{name}' (common/topics.h) is not in the table")

    # Every topic and type named anywhere in the docs exists.
    types = {t for t, _ in topics.values()} | idl
    known = NOT_TOPICS | foxglove_channels(source)
    for path in doc_files(source):
        for number, line in enumerate(open(path, encoding="utf-8"), 1):
            where = f"{rel(source, path)}:{number}"
            for name in re.findall(r"(?<![\w/.])(?:rt/)?rovsim/[A-Za-z0-9_/]*[A-Za-z0-9_]", line):
                plain = re.sub(r"^rt/", "", name)
                plain = re.sub(r"^rovsim/rov(\d+|N)(/|$)", "rovsim/", plain).rstrip("/")
                if plain in topics or plain in known or plain in ("rovsim", "rovsim/sensors"):
                    continue
                if any(t.startswith(plain + "/") for t in topics):
                    continue  # a prefix: rovsim/sensors/...
                error(where, f"'{name}' is no topic of common/topics.h")
            for type_name in re.findall(r"rovsim::msg::(\w+)", line):
                if type_name not in types:
                    error(where, f"rovsim::msg::{type_name} is no type of idl/")
            for type_name in re.findall(r"rovsim_msgs::msg::dds_::(\w+)_", line):
                if type_name not in types:
                    error(where, f"rovsim_msgs::msg::dds_::{type_name}_ is no type of idl/")
    print(f"topics: {len(topics)} in common/topics.h, {len(shown)} rows in docs/processes-and-topics.md")


# ---- commands -------------------------------------------------------------------------------

def command_blocks(path):
    """[(line, reason or None, text)] of every ```sh / ```bash block."""
    lines = open(path, encoding="utf-8").read().split("\n")
    out = []
    i = 0
    while i < len(lines):
        if re.fullmatch(r"```(sh|bash)\s*", lines[i]):
            start = i + 1
            j = i - 1
            while j >= 0 and not lines[j].strip():
                j -= 1
            m = re.search(r"<!--\s*not-run:(.*?)-->", lines[j]) if j >= 0 else None
            reason = m.group(1).strip() if m else None
            i += 1
            body = []
            while i < len(lines) and not lines[i].startswith("```"):
                body.append(lines[i])
                i += 1
            out.append((start, reason, "\n".join(body)))
        i += 1
    return out


def check_commands(source, bin_dir, only):
    env = dict(os.environ, ROVSIM_BIN=bin_dir, PATH=bin_dir + os.pathsep + os.environ["PATH"])
    ran = skipped = 0
    started = time.monotonic()
    for path in doc_files(source):
        name = rel(source, path)
        if only and name != only:
            continue
        for line, reason, text in command_blocks(path):
            where = f"{name}:{line}"
            if reason is not None:
                if not reason:
                    error(where, "`<!-- not-run: -->` without a reason")
                skipped += 1
                continue
            script = re.sub(r"(?<![\w/.])build/bin/", bin_dir.rstrip("/") + "/", text)
            t0 = time.monotonic()
            try:
                run = subprocess.run(["bash", "-euo", "pipefail", "-c", script], cwd=source,
                                     env=env, capture_output=True, text=True, timeout=60)
                code, output = run.returncode, run.stdout + run.stderr
            except subprocess.TimeoutExpired:
                code, output = "timeout (60 s)", ""
            ran += 1
            print(f"{where}: {time.monotonic() - t0:.1f} s, exit {code}")
            if code != 0:
                tail = "\n".join(output.strip().split("\n")[-15:])
                error(where, f"this block exits {code} (mark it `<!-- not-run: REASON -->` on "
                             f"the line before if it cannot run in a test):\n{text}\n--- output:\n{tail}")
    print(f"commands: {ran} blocks run, {skipped} marked not-run, "
          f"{time.monotonic() - started:.1f} s")


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("what", choices=["config", "topics", "commands"])
    parser.add_argument("--source", required=True, help="the repository's root")
    parser.add_argument("--config-keys", help="tests/docs/config_keys (for config)")
    parser.add_argument("--bin", help="the build's bin folder (for commands)")
    parser.add_argument("--only", help="commands: only this file (README.md, docs/x.md)")
    a = parser.parse_args()
    source = os.path.abspath(a.source)
    if a.what == "config":
        check_config(source, a.config_keys)
    elif a.what == "topics":
        check_topics(source)
    else:
        check_commands(source, os.path.abspath(a.bin), a.only)
    for e in errors:
        print(e, file=sys.stderr)
    if errors:
        print(f"{len(errors)} difference(s) between the docs and the code", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
