// Keeps ros2/rovsim_msgs and idl/ from drifting apart, and idl/ inside the rules that other
// vendors need (docs/fleets-hosts-vendors.md "Another DDS vendor"):
// - one .msg per IDL struct, each listed in the package's CMakeLists.txt;
// - the same fields in the same order, each of the same type, array length and string bound
//   (an IDL enum is a uint32 in the .msg, and its enumerators are that message's constants, with
//   the same names and values);
// - ROS 2 names: CamelCase types, snake_case fields, UPPER_CASE constants;
// - every IDL struct @final, no @optional, @appendable or @mutable anywhere, and keys of fixed
//   size (Cyclone writes XCDR2 otherwise, which Fast DDS 2.9 cannot read);
// - no unbounded string and no unbounded sequence (data-sharing needs a fixed maximal size).
//
//   node check_drift.mjs --package ros2/rovsim_msgs --idl idl
import fs from "node:fs";
import path from "node:path";

import { idlStruct, kModule, msgDefinitions, options, typeNames } from "./definitions.mjs";

const args = options(process.argv, ["package", "idl"]);
const msgDir = path.join(args.package, "msg");
let passed = 0;
let failed = 0;

function report(what, problems) {
  if (problems.length === 0) {
    console.log(`ok   ${what}`);
    passed++;
  } else {
    console.log(`FAIL ${what}:\n  ${problems.join("\n  ")}`);
    failed++;
  }
}

function shape(field) {
  const array = field.isArray
    ? `[${field.arrayLength ?? field.arrayLengths?.join("][") ?? ""}${field.arrayUpperBound !== undefined ? `<=${field.arrayUpperBound}` : ""}]`
    : "";
  const bound = field.upperBound !== undefined ? `<=${field.upperBound}` : "";
  return `${field.type}${bound}${array}`;
}

const idlTypes = typeNames(args.idl, ".idl");
const msgTypes = typeNames(msgDir, ".msg");
report("one .msg per .idl", idlTypes.join(",") === msgTypes.join(",")
  ? [] : [`idl/ has [${idlTypes}], msg/ has [${msgTypes}]`]);

const cmake = fs.readFileSync(path.join(args.package, "CMakeLists.txt"), "utf8");
const listed = [...cmake.matchAll(/msg\/([A-Za-z0-9]+)\.msg/g)].map((m) => m[1]).sort();
report("CMakeLists.txt lists every .msg", listed.join(",") === msgTypes.join(",")
  ? [] : [`rosidl_generate_interfaces lists [${listed}], msg/ has [${msgTypes}]`]);

const idlSources = idlTypes.map((n) => fs.readFileSync(path.join(args.idl, `${n}.idl`), "utf8"));
const forbidden = idlSources.flatMap((text, i) =>
  [...text.matchAll(/@(optional|appendable|mutable|extensibility)\b/g)].map(
    (m) => `idl/${idlTypes[i]}.idl uses @${m[1]}`));
report("no @optional, @appendable or @mutable in idl/", forbidden);

for (const name of idlTypes.filter((n) => msgTypes.includes(n))) {
  const problems = [];
  const { struct, enums } = idlStruct(args.idl, name);
  if (struct.annotations?.final === undefined) problems.push(`${kModule}::${name} is not @final`);
  for (const f of struct.definitions) {
    if (f.annotations?.key && (f.type === "string" || f.isArray || f.isComplex)) {
      problems.push(`key ${f.name} is not a fixed-size primitive`);
    }
    // Fast DDS shares memory only for types of a fixed maximal size (common/topic_endpoints.h).
    if (f.type === "string" && f.upperBound === undefined) {
      problems.push(`${f.name}: an unbounded string (give it a bound: string<N>)`);
    }
    if (f.isArray && f.arrayLength === undefined && f.arrayLengths === undefined &&
        f.arrayUpperBound === undefined) {
      problems.push(`${f.name}: an unbounded sequence (give it a bound: sequence<T, N>)`);
    }
  }

  const msg = msgDefinitions(msgDir, name)[0].definitions;
  const msgFields = msg.filter((d) => !d.isConstant);
  const idlFields = struct.definitions;
  const count = Math.max(msgFields.length, idlFields.length);
  for (let i = 0; i < count; i++) {
    const m = msgFields[i];
    const d = idlFields[i];
    if (m === undefined || d === undefined) {
      problems.push(`field ${i}: ${d ? `${d.name} only in the IDL` : `${m.name} only in the .msg`}`);
      continue;
    }
    if (m.name !== d.name || shape(m) !== shape(d) || m.isComplex || d.isComplex) {
      problems.push(`field ${i}: .msg ${shape(m)} ${m.name}, IDL ${shape(d)} ${d.name}`);
    }
    if (!/^[a-z][a-z0-9]*(_[a-z0-9]+)*$/.test(m.name)) problems.push(`${m.name}: not a ROS 2 field name`);
  }

  // The constants the .msg must define: the enumerators of every enum its fields use.
  const wanted = [];
  for (const enumName of new Set(idlFields.map((f) => f.enumType).filter(Boolean))) {
    for (const c of enums.get(enumName).definitions) wanted.push(`uint32 ${c.name}=${c.value}`);
  }
  const constants = msg.filter((d) => d.isConstant);
  const have = constants.map((c) => `${c.type} ${c.name}=${c.value}`);
  const missing = wanted.filter((c) => !have.includes(c));
  const extra = have.filter((c) => !wanted.includes(c));
  if (missing.length > 0) problems.push(`constants missing or different: ${missing.join(", ")}`);
  if (extra.length > 0) problems.push(`constants not in the IDL's enums: ${extra.join(", ")}`);
  for (const c of constants) {
    if (!/^[A-Z][A-Z0-9]*(_[A-Z0-9]+)*$/.test(c.name)) problems.push(`${c.name}: not a ROS 2 constant name`);
  }
  if (!/^[A-Z][A-Za-z0-9]*$/.test(name)) problems.push(`${name}: not a ROS 2 message name`);

  report(`${name}.msg = ${name}.idl (${idlFields.length} fields, ${wanted.length} constants)`, problems);
}
console.log(`${passed} passed, ${failed} failed`);
process.exit(failed === 0 ? 0 : 1);
