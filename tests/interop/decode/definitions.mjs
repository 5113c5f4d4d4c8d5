// Loads the two descriptions of every rovsim type with parsers no one here wrote:
// ros2/rovsim_msgs/msg/<Type>.msg through @foxglove/rosmsg, idl/<Type>.idl through
// @foxglove/omgidl-parser. Both parsers name primitive types alike (uint32, float64, bool, …).
import fs from "node:fs";
import path from "node:path";

import { parseIDL } from "@foxglove/omgidl-parser";
import { parse as parseMsg } from "@foxglove/rosmsg";

export const kModule = "rovsim::msg";

// The text of idl/<name>.idl with every #include "X.idl" replaced by that file's text (each file
// once, included files first): the parser does not preprocess.
export function idlText(idlDir, name, seen = new Set()) {
  if (seen.has(name)) return "";
  seen.add(name);
  const text = fs.readFileSync(path.join(idlDir, `${name}.idl`), "utf8");
  return text.replace(/^#include\s+"([A-Za-z0-9_]+)\.idl"\s*$/gm, (_, included) =>
    idlText(idlDir, included, seen),
  );
}

// Every definition parseIDL makes of idl/<name>.idl: the struct and the enums it can see.
export function idlDefinitions(idlDir, name) {
  return parseIDL(idlText(idlDir, name));
}

// The struct `rovsim::msg::<name>` of idl/<name>.idl, and the enums (name -> definition).
export function idlStruct(idlDir, name) {
  const definitions = idlDefinitions(idlDir, name);
  const struct = definitions.find((d) => d.name === `${kModule}::${name}`);
  if (struct === undefined) throw new Error(`idl/${name}.idl has no struct ${kModule}::${name}`);
  const enums = new Map();
  for (const d of definitions) {
    if (d.aggregatedKind === "module" && d.definitions.every((c) => c.isConstant)) {
      enums.set(d.name, d);
    }
  }
  return { definitions, struct, enums };
}

// Names of the types in a folder: <name>.idl or <name>.msg.
export function typeNames(dir, extension) {
  return fs
    .readdirSync(dir)
    .filter((f) => f.endsWith(extension))
    .map((f) => f.slice(0, -extension.length))
    .sort();
}

// The definitions of ros2/rovsim_msgs/msg/<name>.msg (a ROS 2 message, root first).
export function msgDefinitions(msgDir, name) {
  const text = fs.readFileSync(path.join(msgDir, `${name}.msg`), "utf8");
  return parseMsg(text, { ros2: true });
}

// Command-line options --key value.
export function options(argv, keys) {
  const out = {};
  for (let i = 2; i < argv.length; i += 2) {
    const key = argv[i].replace(/^--/, "");
    if (!keys.includes(key) || argv[i + 1] === undefined) {
      throw new Error(`usage: ${keys.map((k) => `--${k} DIR`).join(" ")}`);
    }
    out[key] = argv[i + 1];
  }
  for (const k of keys) if (out[k] === undefined) throw new Error(`missing --${k}`);
  return out;
}
