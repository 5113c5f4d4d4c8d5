// Clients of a running rov_foxglove on the library the Foxglove and Lichtblick apps use
// (@foxglove/ws-protocol's FoxgloveClient over `ws`), until the server closes (the run's end):
//   - `--clients N` clients subscribe to every channel as it is advertised; each message is
//     decoded with its channel's own schema (omgidl by @foxglove/omgidl-serialization, json by
//     JSON.parse); every decode error is a failure;
//   - the last `--stall K` of them stop reading their socket once subscribed (a stalled client);
//   - `--publish WORDS` advertises rovsim/disturbance_cmd from the first client and publishes
//     {"command": WORDS} once the state runs (clientPublish); `--publish-refused WORDS` then
//     publishes words rov_inject refuses, which must come back as a status error;
//   - at the end, with CSV_DIR: the first client's states equal state.csv's rows of the same
//     seq (seq, sim_time, η, ν, thrust), its states have no gap in seq (it was not slowed by the
//     stalled one), each loop channel, tf, scene and tracking_error got messages, and with
//     --publish the disturbance.csv rows after it carry the preset. Prints the state rate seen
//     and the run's on-time fraction (SUMMARY).
//   - `--seabed ASC` (a scenario with a seabed, its grid's ESRI ASCII file, values: depth at the
//     NED origin, as config/bluerov2-survey's): each healthy client got rovsim/seabed exactly
//     once (latched, not every frame), one triangle mesh whose vertices are the file's samples,
//     read here from the file itself (count, position, depth to 1e-9), every triangle facing up;
//     and rovsim/dvl_beams, four segments from the vehicle, each as long as dvl.csv's beam range
//     of the same sim time, green exactly when dvl.csv says the beam is valid.
//
//   node live_client.mjs URL [--clients N] [--stall K] [--publish WORDS] [--csv CSV_DIR]
//                        [--summary SUMMARY] [--connect-timeout S] [--seabed ASC]
// Exit 1 on any failure.
import fs from "node:fs";
import path from "node:path";

import { parseIDL } from "@foxglove/omgidl-parser";
import { MessageReader } from "@foxglove/omgidl-serialization";
import wsProtocol from "@foxglove/ws-protocol";
import WebSocket from "ws";

const { FoxgloveClient } = wsProtocol;

const args = process.argv.slice(2);
const url = args[0];
const opt = (name, fallback) => {
  const i = args.indexOf(name);
  return i >= 0 ? args[i + 1] : fallback;
};
const clientCount = Number(opt("--clients", "1"));
const stallCount = Number(opt("--stall", "0"));
const publishWords = opt("--publish", "");
const refusedWords = opt("--publish-refused", "");  // must come back as a status error
const csvDir = opt("--csv", "");
const summaryFile = opt("--summary", "");
const connectTimeoutS = Number(opt("--connect-timeout", "30"));
const seabedAsc = opt("--seabed", "");
if (!url) {
  console.error("usage: node live_client.mjs URL [--clients N] [--stall K] [--publish WORDS] [--csv DIR]");
  process.exit(2);
}

let failures = 0;
const fail = (text) => {
  if (failures++ < 10) console.error(`FAIL: ${text}`);
};

const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

// A stalled client reads nothing, not even the server's close: it ends when the healthy ones
// have seen the server close.
let healthyDone;
const healthyClosed = new Promise((r) => { healthyDone = r; });

// One client; resolves when its connection closes.
function runClient(index, stalled) {
  return new Promise((resolve) => {
    const stats = { index, stalled, messages: 0, byTopic: new Map(), states: [], firstStateWall: 0,
                    lastStateWall: 0, presets: [], publishedAtSeq: null, statuses: [],
                    seabed: [], beams: [] };
    const ws = new WebSocket(url, [FoxgloveClient.SUPPORTED_SUBPROTOCOL]);
    ws.on("error", () => {});  // reported through close
    const client = new FoxgloveClient({ ws });
    const channels = new Map();  // subscription id → { topic, decode }
    let opened = false;
    let publishChannel = null;
    client.on("open", () => { opened = true; });
    client.on("status", (s) => stats.statuses.push(s));
    client.on("advertise", (list) => {
      for (const c of list) {
        let decode;
        try {
          if (c.encoding === "cdr") {
            if (c.schemaEncoding !== "omgidl") fail(`${c.topic}: schemaEncoding ${c.schemaEncoding}`);
            const reader = new MessageReader(c.schemaName, parseIDL(c.schema));
            decode = (view) => reader.readMessage(new Uint8Array(view.buffer, view.byteOffset, view.byteLength));
          } else if (c.encoding === "json") {
            if (c.schemaEncoding !== "jsonschema") fail(`${c.topic}: schemaEncoding ${c.schemaEncoding}`);
            JSON.parse(c.schema);
            const text = new TextDecoder();
            decode = (view) => JSON.parse(text.decode(view));
          } else {
            fail(`${c.topic}: encoding ${c.encoding}`);
            continue;
          }
        } catch (e) {
          fail(`${c.topic}: its schema does not parse: ${e}`);
          continue;
        }
        const id = client.subscribe(c.id);
        channels.set(id, { topic: c.topic, decode });
      }
      if (stalled && ws._socket && !stats.paused) {
        ws._socket.pause();  // reads nothing more
        stats.paused = true;
        healthyClosed.then(() => {
          ws.terminate();
          resolve(stats);
        });
      }
    });
    client.on("message", ({ subscriptionId, timestamp, data }) => {
      const channel = channels.get(subscriptionId);
      if (!channel) return fail(`a message for unknown subscription ${subscriptionId}`);
      let m;
      try {
        m = channel.decode(data);
      } catch (e) {
        return fail(`${channel.topic}: decode: ${e}`);
      }
      ++stats.messages;
      stats.byTopic.set(channel.topic, (stats.byTopic.get(channel.topic) ?? 0) + 1);
      if (channel.topic === "rovsim/state") {
        if (m.running) {
          const now = performance.now();
          if (stats.firstStateWall === 0) stats.firstStateWall = now;
          stats.lastStateWall = now;
        }
        if (BigInt(Math.round(m.sim_time * 1e9)) !== timestamp && m.sim_time > 0) {
          fail("state: log time is not its sim_time");
        }
        stats.states.push({ seq: m.seq, sim_time: m.sim_time, eta: Array.from(m.eta),
                            nu: Array.from(m.nu), thrust: Array.from(m.thrust), running: m.running });
        if (publishWords && index === 0 && publishChannel === null && m.running && m.sim_time > 0.5) {
          publishChannel = client.advertise({ topic: "rovsim/disturbance_cmd", encoding: "json",
                                              schemaName: "rovsim.InjectCommand" });
          client.sendMessage(publishChannel,
                             new TextEncoder().encode(JSON.stringify({ command: publishWords })));
          stats.publishedAtSeq = m.seq;
          stats.publishedAtTime = m.sim_time;
          if (refusedWords) {
            client.sendMessage(publishChannel,
                               new TextEncoder().encode(JSON.stringify({ command: refusedWords })));
          }
        }
      }
      if (channel.topic === "rovsim/disturbance_active") stats.presets.push(m.preset);
      if (channel.topic === "rovsim/seabed") stats.seabed.push(m);
      if (channel.topic === "rovsim/dvl_beams") stats.beams.push(m);
    });
    client.on("close", () => {
      if (!opened) {
        resolve(null);  // not up yet: retried
        return;
      }
      resolve(stats);
    });
  });
}

async function connectWithRetry(index, stalled) {
  const deadline = performance.now() + connectTimeoutS * 1000;
  for (;;) {
    const stats = await runClient(index, stalled);
    if (stats) return stats;
    if (performance.now() > deadline) {
      fail(`client ${index}: no server at ${url} within ${connectTimeoutS} s`);
      return null;
    }
    await sleep(200);
  }
}

const healthy = Array.from({ length: clientCount - stallCount }, (_, i) => connectWithRetry(i, false));
const stalledClients = Array.from({ length: stallCount },
                                  (_, i) => connectWithRetry(clientCount - stallCount + i, true));
const results = await Promise.all(healthy);
healthyDone();
results.push(...(await Promise.all(stalledClients)));

function readCsv(name) {
  const lines = fs.readFileSync(path.join(csvDir, `${name}.csv`), "utf8").trim().split("\n");
  const header = lines[0].split(",");
  return lines.slice(1).map((l) => {
    const cells = l.split(",");
    return Object.fromEntries(header.map((h, i) => [h, cells[i]]));
  });
}

for (const r of results) {
  if (!r) continue;
  const running = r.states.filter((s) => s.running);
  const seconds = (r.lastStateWall - r.firstStateWall) / 1000;
  const rate = seconds > 0 ? (running.length - 1) / seconds : 0;
  console.log(`client ${r.index}${r.stalled ? " (stalled)" : ""}: ${r.messages} messages decoded, ` +
              `${running.length} running states, state ${rate.toFixed(1)} Hz seen over ${seconds.toFixed(2)} s`);
  for (const s of r.statuses) console.log(`  status from server: level ${s.level}: ${s.message}`);
  if (refusedWords && r.index === 0 && !r.statuses.some((s) => s.level === 2)) {
    fail(`clientPublish '${refusedWords}' was not refused with a status error`);
  }
  if (r.stalled) continue;
  const expected = ["rovsim/state", "rovsim/wrench_cmd", "rovsim/thrust_cmd", "rovsim/disturbance",
                    "rovsim/controller_status", "rovsim/disturbance_active", "rovsim/tf",
                    "rovsim/scene", "rovsim/tracking_error"];
  for (const topic of expected) {
    if (!(r.byTopic.get(topic) > 0)) fail(`client ${r.index}: no message on ${topic}`);
  }
  console.log(`  per channel: ${[...r.byTopic].map(([t, n]) => `${t}=${n}`).join(" ")}`);
  // Not slowed by the stalled client: every running state, no gap in seq.
  for (let i = 1; i < running.length; ++i) {
    if (BigInt(running[i].seq) !== BigInt(running[i - 1].seq) + 1n) {
      fail(`client ${r.index}: state seq ${running[i - 1].seq} then ${running[i].seq}`);
      break;
    }
  }
}

const first = results[0];
if (first && csvDir) {
  const csv = readCsv("state");
  const bySeq = new Map(csv.map((row) => [BigInt(row.seq), row]));
  const eta = ["x", "y", "z", "phi", "theta", "psi"];
  const nu = ["u", "v", "w", "p", "q", "r"];
  let compared = 0;
  for (const s of first.states) {
    if (!(s.sim_time > 0)) continue;  // the record starts after t = 0
    const row = bySeq.get(BigInt(s.seq));
    if (!row) continue;  // past the record's duration
    const problems = [];
    if (Number(row.sim_time) !== s.sim_time) problems.push(`sim_time ${s.sim_time} vs ${row.sim_time}`);
    eta.forEach((k, j) => Number(row[k]) !== s.eta[j] && problems.push(`${k} ${s.eta[j]} vs ${row[k]}`));
    nu.forEach((k, j) => Number(row[k]) !== s.nu[j] && problems.push(`${k}`));
    s.thrust.forEach((f, j) => Number(row[`f${j + 1}`]) !== f && problems.push(`f${j + 1}`));
    if (problems.length > 0) fail(`state seq ${s.seq}: ${problems.join(", ")}`);
    ++compared;
  }
  console.log(`state: ${compared} of ${first.states.length} received states equal to state.csv's rows (seq, sim_time, eta, nu, thrust); the CSV has ${csv.length}`);
  if (compared < csv.length * 0.5) fail(`only ${compared} states compared`);
  if (publishWords) {
    // disturbance.csv writes the preset as its enum's number (DisturbancePreset).
    const preset = String(["none", "small", "medium", "large"].indexOf(publishWords.split(/\s+/)[1]));
    const rows = readCsv("disturbance");
    const after = rows.filter((row) => Number(row.sim_time) > first.publishedAtTime + 0.5);
    const before = rows.filter((row) => Number(row.sim_time) <= first.publishedAtTime);
    console.log(`clientPublish '${publishWords}' at sim time ${first.publishedAtTime}: disturbance.csv ` +
                `preset ${before.length ? before[before.length - 1].preset : "?"} before, ` +
                `${after.length ? after[after.length - 1].preset : "?"} after`);
    if (after.length === 0 || after.some((row) => row.preset !== preset)) {
      fail(`disturbance.csv: preset is not ${preset} from 0.5 s after the clientPublish`);
    }
  }
}
// An ESRI ASCII grid (values: depth, origin at the NED origin): NED (north, east) → depth.
function readAsc(file) {
  const lines = fs.readFileSync(file, "utf8").split("\n").map((l) => l.trim()).filter((l) => l);
  const header = {};
  let row = 0;
  while (/^[a-zA-Z]/.test(lines[row])) {
    const [key, value] = lines[row].split(/\s+/);
    header[key.toLowerCase()] = Number(value);
    ++row;
  }
  const cell = header.cellsize;
  const x0 = header.xllcenter ?? header.xllcorner + cell / 2;  // east of column 0
  const y0 = header.yllcenter ?? header.yllcorner + cell / 2;  // north of the last row
  const values = lines.slice(row).map((l) => l.split(/\s+/).map(Number));
  const samples = new Map();
  values.forEach((cells, r) => cells.forEach((v, c) => {
    const north = y0 + (header.nrows - 1 - r) * cell, east = x0 + c * cell;
    samples.set(`${north.toFixed(6)},${east.toFixed(6)}`, v);
  }));
  return { count: header.ncols * header.nrows, samples };
}

if (seabedAsc) {
  const grid = readAsc(seabedAsc);
  const dvl = readCsv("dvl");
  const dvlByTime = new Map(dvl.map((row) => [Number(row.sim_time), row]));
  for (const r of results) {
    if (!r || r.stalled) continue;
    if (r.seabed.length !== 1) fail(`client ${r.index}: ${r.seabed.length} rovsim/seabed messages, not 1`);
    const entity = r.seabed[0]?.entities?.find((e) => e.id === "seabed");
    const mesh = entity?.triangles?.[0];
    if (!mesh) {
      fail(`client ${r.index}: no seabed mesh`);
      continue;
    }
    if (entity.frame_id !== "world") fail(`seabed: frame ${entity.frame_id}`);
    if (mesh.points.length !== grid.count) fail(`seabed: ${mesh.points.length} vertices, the grid has ${grid.count}`);
    let worst = 0;
    for (const p of mesh.points) {  // world: x north, y west, z up
      const depth = grid.samples.get(`${p.x.toFixed(6)},${(-p.y).toFixed(6)}`);
      if (depth === undefined) {
        fail(`seabed: vertex (${p.x}, ${p.y}) is no sample of the grid`);
        break;
      }
      worst = Math.max(worst, Math.abs(-p.z - depth));
    }
    if (worst > 1e-9) fail(`seabed: a vertex's depth is ${worst} m off the file's`);
    let down = 0;
    for (let t = 0; t < mesh.indices.length; t += 3) {
      const [a, b, c] = [0, 1, 2].map((k) => mesh.points[mesh.indices[t + k]]);
      const nz = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
      if (!(nz > 0)) ++down;
    }
    if (mesh.indices.length === 0 || down > 0) fail(`seabed: ${down} of ${mesh.indices.length / 3} triangles not facing up`);
    console.log(`client ${r.index}: rovsim/seabed ${r.seabed.length} message, ${mesh.points.length} vertices ` +
                `(the grid's ${grid.count}, depths within ${worst} m of the file's), ` +
                `${mesh.indices.length / 3} triangles, ${down} not facing up`);
    let compared = 0, green = 0, mismatched = 0;
    for (const m of r.beams) {
      const e = m.entities[0];
      const t = e.timestamp.sec + e.timestamp.nsec * 1e-9;
      const row = dvlByTime.get(t) ?? dvl.find((x) => Math.abs(Number(x.sim_time) - t) < 1e-6);
      if (!row) continue;
      if (e.lines.length !== 4) fail(`dvl_beams: ${e.lines.length} lines`);
      e.lines.forEach((line, k) => {
        const [from, to] = line.points;
        const length = Math.hypot(to.x - from.x, to.y - from.y, to.z - from.z);
        const range = Number(row[`beam${k + 1}_range`]);
        const valid = row[`beam${k + 1}_valid`] === "1" || row[`beam${k + 1}_valid`] === "true";
        const isGreen = line.color.g > 0.5 && line.color.r < 0.5;
        if ((range > 0 && Math.abs(length - range) > 1e-6 * Math.max(1, range)) || isGreen !== valid ||
            Math.hypot(from.x, from.y, from.z) !== 0 || !(to.z < 0)) {
          if (mismatched++ < 3) fail(`dvl_beams at ${t}: beam ${k + 1} length ${length} green ${isGreen}, dvl.csv ${range} valid ${valid}`);
        }
        if (isGreen) ++green;
      });
      ++compared;
    }
    console.log(`client ${r.index}: rovsim/dvl_beams ${r.beams.length} messages, ${compared} matched to dvl.csv ` +
                `rows, ${green} green beams, ${mismatched} beams unlike their row`);
    if (compared === 0) fail(`client ${r.index}: no rovsim/dvl_beams message matched a dvl.csv row`);
    if (green === 0) fail(`client ${r.index}: no valid (green) beam`);
  }
}
if (summaryFile && fs.existsSync(summaryFile)) {
  const summary = JSON.parse(fs.readFileSync(summaryFile, "utf8"));
  console.log(`run: on-time fraction ${summary.on_time_fraction} (${summary.on_time_steps} steps), ` +
              `${clientCount} clients, ${stallCount} stalled`);
}
if (failures > 0) {
  console.error(`${failures} failures`);
  process.exit(1);
}
console.log("OK");
