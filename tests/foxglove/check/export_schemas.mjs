// Writes the JSON schemas of the well-known Foxglove types rov_foxglove emits, as
// @foxglove/schemas 2.1.0 ships them, into foxglove/schemas/ (compiled into rov_foxglove by
// foxglove/CMakeLists.txt). check_schemas.mjs, a ctest, checks the committed copies against the
// package. Run again after changing the package's version:
//   node export_schemas.mjs ../../../foxglove/schemas
import fs from "node:fs";
import path from "node:path";
import { createRequire } from "node:module";

export const kTypes = ["FrameTransform", "SceneUpdate"];

const require = createRequire(import.meta.url);
export function packageSchema(type) {
  const schemas = require("@foxglove/schemas/jsonschema");
  return JSON.stringify(schemas[type], null, 2) + "\n";
}

if (process.argv[1] === new URL(import.meta.url).pathname) {
  const out = process.argv[2];
  if (!out) {
    console.error("usage: node export_schemas.mjs DIR");
    process.exit(2);
  }
  fs.mkdirSync(out, { recursive: true });
  for (const type of kTypes) fs.writeFileSync(path.join(out, `foxglove.${type}.json`), packageSchema(type));
}
