// Decodes every message of an MCAP file that rov_monitor --mcap wrote, with the schema the file
// itself carries (omgidl, parsed by @foxglove/omgidl-parser, read by
// @foxglove/omgidl-serialization: what the Foxglove and Lichtblick apps use), and compares the
// decoded rovsim/state samples with the same run's state.csv, field by field (seq, sim_time, η,
// ν and every thruster's thrust), and every topic's count with its CSV's rows. Exit 1 on any
// decode error or difference.
//
//   node decode_mcap.mjs FILE CSV_DIR
import fs from "node:fs";
import path from "node:path";

import { parseIDL } from "@foxglove/omgidl-parser";
import { MessageReader } from "@foxglove/omgidl-serialization";
import { McapIndexedReader } from "@mcap/core";

const [file, csvDir] = process.argv.slice(2);
if (!file || !csvDir) {
  console.error("usage: node decode_mcap.mjs FILE CSV_DIR");
  process.exit(2);
}

function readCsv(name) {
  const lines = fs.readFileSync(path.join(csvDir, `${name}.csv`), "utf8").trim().split("\n");
  const header = lines[0].split(",");
  return lines.slice(1).map((l) => {
    const cells = l.split(",");
    return Object.fromEntries(header.map((h, i) => [h, cells[i]]));
  });
}

const handle = await fs.promises.open(file, "r");
const readable = {
  size: async () => BigInt((await handle.stat()).size),
  read: async (offset, length) => {
    const buffer = new Uint8Array(Number(length));
    await handle.read(buffer, 0, Number(length), Number(offset));
    return buffer;
  },
};
const reader = await McapIndexedReader.Initialize({ readable });
const readers = new Map();
for (const [id, channel] of reader.channelsById) {
  const schema = reader.schemasById.get(channel.schemaId);
  const text = new TextDecoder().decode(schema.data);
  readers.set(id, { topic: channel.topic, reader: new MessageReader(schema.name, parseIDL(text)) });
}

let failures = 0;
const counts = new Map();
const states = [];
for await (const message of reader.readMessages()) {
  const entry = readers.get(message.channelId);
  let decoded;
  try {
    decoded = entry.reader.readMessage(message.data);
  } catch (e) {
    if (failures++ < 5) console.error(`FAIL: ${entry.topic} message ${message.sequence}: ${e}`);
    continue;
  }
  counts.set(entry.topic, (counts.get(entry.topic) ?? 0) + 1);
  if (entry.topic.endsWith("/state")) states.push(decoded);
  if (BigInt(Math.round(decoded.sim_time * 1e9)) !== message.logTime) {
    if (failures++ < 5) console.error(`FAIL: ${entry.topic} log time is not its sim_time`);
  }
}

const shortNames = { state: "state", wrench_cmd: "wrench_cmd", thrust_cmd: "thrust_cmd",
                     disturbance: "disturbance", controller_status: "controller_status",
                     // the sensing topics of a record_sensing monitor (docs/sensing.md)
                     dvl: "dvl", depth: "depth", ahrs: "ahrs", usbl: "usbl", nav_state: "nav_state" };
for (const [topic, count] of counts) {
  const name = shortNames[topic.split("/").pop()];
  const rows = readCsv(name).length;
  console.log(`${topic.padEnd(32)} ${String(count).padStart(6)} decoded, ${rows} CSV rows`);
  if (count !== rows) {
    failures++;
    console.error(`FAIL: ${topic}: ${count} messages, ${rows} rows in ${name}.csv`);
  }
}

// The CSV writes the shortest text that reads back to the same double: parse and compare exactly.
const csv = readCsv("state");
const eta = ["x", "y", "z", "phi", "theta", "psi"];
const nu = ["u", "v", "w", "p", "q", "r"];
let compared = 0;
for (let i = 0; i < Math.min(csv.length, states.length); ++i) {
  const row = csv[i];
  const s = states[i];
  const problems = [];
  if (BigInt(row.seq) !== BigInt(s.seq)) problems.push(`seq ${s.seq} vs ${row.seq}`);
  if (Number(row.sim_time) !== s.sim_time) problems.push(`sim_time ${s.sim_time}`);
  eta.forEach((k, j) => Number(row[k]) !== s.eta[j] && problems.push(`${k} ${s.eta[j]} vs ${row[k]}`));
  nu.forEach((k, j) => Number(row[k]) !== s.nu[j] && problems.push(`${k} ${s.nu[j]} vs ${row[k]}`));
  const thrust = Array.from(s.thrust);
  thrust.forEach((f, j) => Number(row[`f${j + 1}`]) !== f && problems.push(`f${j + 1}`));
  if (`f${thrust.length + 1}` in row) problems.push("more thrust columns than thrusters");
  if (problems.length > 0) {
    if (failures++ < 5) console.error(`FAIL: state ${i}: ${problems.join(", ")}`);
  }
  ++compared;
}
console.log(`state: ${compared} samples equal to state.csv (seq, sim_time, eta, nu, thrust)`);
await handle.close();
if (failures > 0) {
  console.error(`${failures} failures`);
  process.exit(1);
}
