// The layout proof of ros2/rovsim_msgs: every sample that tests/interop/serialized_samples wrote
// (Fast DDS's own serialization, encapsulation header included) is decoded twice, with
// @foxglove/rosmsg2-serialization against the shipped .msg file and with
// @foxglove/omgidl-serialization against idl/, and every field of both decodings must equal the
// value that was serialized: same names, same order, same types, same values, no field left.
//
//   node decode_samples.mjs --samples DIR --msg ros2/rovsim_msgs/msg --idl idl
import fs from "node:fs";
import path from "node:path";

import { MessageReader as IdlReader } from "@foxglove/omgidl-serialization";
import { MessageReader as Ros2Reader } from "@foxglove/rosmsg2-serialization";

import { idlDefinitions, kModule, msgDefinitions, options, typeNames } from "./definitions.mjs";

const args = options(process.argv, ["samples", "msg", "idl"]);
let passed = 0;
let failed = 0;

// Whether a decoded scalar is the value sent, in the JavaScript type its CDR type decodes to.
function same(type, expected, decoded) {
  switch (type) {
    case "uint64":
    case "int64":
      return typeof decoded === "bigint" && decoded === BigInt(expected);
    case "float64":
      return typeof decoded === "number" && Object.is(decoded, expected);
    case "uint32":
    case "uint16":
      return typeof decoded === "number" && decoded === expected;
    case "bool":
      return typeof decoded === "boolean" && decoded === expected;
    case "string":
      return typeof decoded === "string" && decoded === expected;
    default:
      return false;
  }
}

function show(v) {
  if (ArrayBuffer.isView(v) || Array.isArray(v)) return `[${Array.from(v, show).join(", ")}]`;
  return typeof v === "bigint" ? `${v}n` : JSON.stringify(v);
}

// Compares one decoding with the fields that were serialized; returns the mismatches.
function compare(decoder, decoded, fields) {
  const problems = [];
  const names = fields.map((f) => f.name);
  const keys = Object.keys(decoded);
  if (keys.join(",") !== names.join(",")) {
    problems.push(`${decoder}: fields [${keys}] instead of [${names}]`);
  }
  for (const f of fields) {
    const value = decoded[f.name];
    if (Array.isArray(f.value)) {
      const isArray = ArrayBuffer.isView(value) || Array.isArray(value);
      const cells = isArray ? Array.from(value) : [];
      if (!isArray || cells.length !== f.value.length || f.value.some((e, i) => !same(f.type, e, cells[i]))) {
        problems.push(`${decoder}: ${f.name} = ${show(value)}, sent ${show(f.value)}`);
      }
    } else if (!same(f.type, f.value, value)) {
      problems.push(`${decoder}: ${f.name} = ${show(value)}, sent ${show(f.value)}`);
    }
  }
  return problems;
}

const samples = typeNames(args.samples, ".json");
const idlTypes = typeNames(args.idl, ".idl");
if (samples.length === 0 || samples.join(",") !== idlTypes.join(",")) {
  console.log(`FAIL samples of [${samples}] but idl/ has [${idlTypes}]: every type needs one`);
  failed++;
}
for (const name of samples) {
  const sent = JSON.parse(fs.readFileSync(path.join(args.samples, `${name}.json`), "utf8"));
  const bytes = fs.readFileSync(path.join(args.samples, `${name}.cdr`));
  const problems = [];
  if (sent.type !== `${kModule}::${name}`) problems.push(`registered as ${sent.type}`);
  if (bytes.length !== sent.bytes) problems.push(`${bytes.length} bytes on file, ${sent.bytes} sent`);

  const ros2 = new Ros2Reader(msgDefinitions(args.msg, name));
  const fromMsg = ros2.readMessage(bytes);
  problems.push(...compare("ros2 .msg", fromMsg, sent.fields));
  if (ros2.lastReadHadTrailingBytes()) {
    problems.push(`ros2 .msg: read ${ros2.lastReadByteLength()} of ${bytes.length} bytes`);
  }

  const idl = new IdlReader(`${kModule}::${name}`, idlDefinitions(args.idl, name));
  problems.push(...compare("omg idl", idl.readMessage(bytes), sent.fields));

  if (problems.length === 0) {
    console.log(`ok   ${name}: ${sent.fields.length} fields, ${bytes.length} bytes, ` +
                `same values from ${name}.msg and ${name}.idl`);
    passed++;
  } else {
    console.log(`FAIL ${name}:\n  ${problems.join("\n  ")}`);
    failed++;
  }
}
console.log(`${passed} passed, ${failed} failed`);
process.exit(failed === 0 ? 0 : 1);
