// The scene channels against Foxglove's own definitions of their schemas (@foxglove/schemas
// 2.1.0, what the apps' 3D panel reads):
//   1. rov_foxglove's compiled-in JSON schemas (foxglove/schemas/*.json) are the package's;
//   2. each sample message (foxglove_scene_sample) has exactly the fields of the type's OMG IDL,
//      as the package generates it, each of its IDL type (numbers, strings, booleans,
//      sequences, nested structs, recursively), and serializes to CDR and back with
//      @foxglove/omgidl-serialization to the same values;
//   3. rovsim.TrackingError's samples have every field their own schema requires.
//   node check_schemas.mjs SCHEMA_DIR SAMPLE_DIR
import fs from "node:fs";
import path from "node:path";
import { createRequire } from "node:module";

import { parseIDL } from "@foxglove/omgidl-parser";
import { MessageReader, MessageWriter } from "@foxglove/omgidl-serialization";

import { kTypes, packageSchema } from "./export_schemas.mjs";

const require = createRequire(import.meta.url);
const { generateOmgIdl } = require("@foxglove/schemas/dist/internal/generateOmgIdl");
const { foxgloveMessageSchemas, foxgloveEnumSchemas } = require("@foxglove/schemas/internal");

const [schemaDir, sampleDir] = process.argv.slice(2);
let failures = 0;
const fail = (t) => {
  if (failures++ < 20) console.error(`FAIL: ${t}`);
};

for (const type of kTypes) {
  const file = path.join(schemaDir, `foxglove.${type}.json`);
  if (fs.readFileSync(file, "utf8") !== packageSchema(type)) fail(`${file} differs from @foxglove/schemas'`);
  else console.log(`${file}: the package's JSON schema`);
}

// Every type's IDL in one text (readers ignore #include): enums first.
let idl = "";
for (const s of Object.values(foxgloveEnumSchemas)) idl += generateOmgIdl(s) + "\n";
for (const s of Object.values(foxgloveMessageSchemas)) idl += generateOmgIdl(s) + "\n";
const definitions = parseIDL(idl);
const byName = new Map(definitions.map((d) => [d.name, d]));

const numeric = new Set(["float32", "float64", "int8", "uint8", "int16", "uint16", "int32", "uint32",
                         "int64", "uint64"]);
function check(value, typeName, where) {
  const def = byName.get(typeName);
  if (!def) return fail(`${where}: no IDL type ${typeName}`);
  if (typeof value !== "object" || value === null || Array.isArray(value)) return fail(`${where}: not an object`);
  const fields = def.definitions.filter((f) => !f.isConstant);
  const names = new Set(fields.map((f) => f.name));
  for (const key of Object.keys(value)) if (!names.has(key)) fail(`${where}.${key}: not a field of ${typeName}`);
  for (const f of fields) {
    const v = value[f.name];
    const at = `${where}.${f.name}`;
    if (v === undefined) {
      fail(`${at}: missing`);
      continue;
    }
    const items = f.isArray ? v : [v];
    if (f.isArray && !Array.isArray(v)) {
      fail(`${at}: not a sequence`);
      continue;
    }
    items.forEach((item, i) => {
      const here = f.isArray ? `${at}[${i}]` : at;
      if (f.isComplex) check(item, f.type, here);
      else if (numeric.has(f.type)) { if (typeof item !== "number" || !Number.isFinite(item)) fail(`${here}: not a finite number`); }
      else if (f.type === "string") { if (typeof item !== "string") fail(`${here}: not a string`); }
      else if (f.type === "bool") { if (typeof item !== "boolean") fail(`${here}: not a boolean`); }
      else fail(`${here}: unchecked type ${f.type}`);
    });
  }
}

function close(a, b, where) {
  if (typeof a === "number") {
    if (Math.abs(a - Number(b)) > 1e-9 * Math.max(1, Math.abs(a))) fail(`${where}: ${a} came back as ${b}`);
  } else if (Array.isArray(a)) {
    a.forEach((x, i) => close(x, b[i], `${where}[${i}]`));
  } else if (typeof a === "object") {
    for (const k of Object.keys(a)) close(a[k], b[k], `${where}.${k}`);
  } else if (a !== b) fail(`${where}: ${a} came back as ${b}`);
}

// foxglove.TYPE.json and any foxglove.TYPE.WHAT.json (another message of that type, e.g. the
// seabed's mesh).
const samples = fs.readdirSync(sampleDir).sort();
for (const type of kTypes) {
  const files = samples.filter((f) => f === `foxglove.${type}.json` ||
                                      (f.startsWith(`foxglove.${type}.`) && f.endsWith(".json")));
  if (!files.includes(`foxglove.${type}.json`)) fail(`no sample foxglove.${type}.json`);
  for (const file of files) {
    const message = JSON.parse(fs.readFileSync(path.join(sampleDir, file), "utf8"));
    const before = failures;
    check(message, `foxglove::${type}`, file);
    const writer = new MessageWriter(`foxglove::${type}`, definitions, { kind: 0x01 });
    const back = new MessageReader(`foxglove::${type}`, definitions).readMessage(writer.writeMessage(message));
    close(message, back, file);
    console.log(`${file}: sample ${failures === before ? "matches" : "does not match"} the package's OMG IDL (fields, types, CDR round trip)`);
  }
}

const ownSchema = JSON.parse(fs.readFileSync(path.join(sampleDir, "rovsim.TrackingError.json"), "utf8"));
for (const key of ["timestamp", "sim_time", "x", "y", "z", "roll", "pitch", "yaw", "position_norm"]) {
  if (!(key in ownSchema)) fail(`rovsim.TrackingError: no ${key}`);
}
if (failures > 0) {
  console.error(`${failures} failures`);
  process.exit(1);
}
console.log("OK");
