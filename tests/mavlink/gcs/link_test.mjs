// rov_mavlink from outside, over UDP: the heartbeat's fields, the streams and the commands that
// change their rates, then a flood of garbage, bad-checksum and oversized datagrams, which the
// vehicle must count (its SYS_STATUS errors_count1..4, mavlink/mavlink_vehicle.h) while its
// streams go on. With --refused-mode M (a mode the vehicle cannot fly: ALT_HOLD on the
// six-thruster BlueROV2, which does not control pitch), armed: M denied with its reason, and the
// HEARTBEAT goes on saying the mode the controller flies (MANUAL), then SURFACE, which it flies.
//   node link_test.mjs --gcs-port P --sysid N [--thrusters N] [--refused-mode M] [--summary FILE]
import fs from 'node:fs';
import { GroundStation, check, sleep, minimal, common } from './ground_station.mjs';

const args = Object.fromEntries(process.argv.slice(2).reduce((pairs, a, i, all) => {
  if (a.startsWith('--')) pairs.push([a.slice(2), all[i + 1]]);
  return pairs;
}, []));
const gcsPort = Number(args['gcs-port']);
const sysid = Number(args.sysid ?? 1);
const summary = {};

const gcs = new GroundStation({ port: gcsPort });
await gcs.start();

// 1. The heartbeat: an ArduSub vehicle's, from system = vehicle id, component 1.
const hb = await gcs.waitFor('HEARTBEAT', { sysid, timeout_s: 60 });
check(hb.compid === 1, `HEARTBEAT from system ${hb.sysid} component ${hb.compid}`);
check(hb.data.type === minimal.MavType.SUBMARINE, `type ${hb.data.type} = MAV_TYPE_SUBMARINE (12)`);
check(hb.data.autopilot === minimal.MavAutopilot.ARDUPILOTMEGA, `autopilot ${hb.data.autopilot} = MAV_AUTOPILOT_ARDUPILOTMEGA (3)`);
check(hb.data.customMode === 19, `custom_mode ${hb.data.customMode} = MANUAL (19), ArduSub's mode at boot`);
check((hb.data.baseMode & 1) === 1 && (hb.data.baseMode & 128) === 0,
  `base_mode ${hb.data.baseMode}: custom mode enabled, disarmed`);
check(hb.data.mavlinkVersion === 3, `mavlink_version ${hb.data.mavlinkVersion}`);
gcs.startHeartbeats();

// 2. Every stream arrives; rates over 5 s (printed: a benchmark under this machine's load).
await gcs.waitFor('ATTITUDE', { sysid, timeout_s: 30 });
let t0 = gcs.now();
await sleep(5000);
let t1 = gcs.now();
const rates = {};
for (const name of ['HEARTBEAT', 'SYS_STATUS', 'SYSTEM_TIME', 'ATTITUDE', 'LOCAL_POSITION_NED',
  'GLOBAL_POSITION_INT', 'VFR_HUD', 'SCALED_PRESSURE2', 'SERVO_OUTPUT_RAW']) {
  const n = gcs.between(name, sysid, t0, t1).length;
  rates[name] = n / (t1 - t0);
  check(n > 0, `${name}: ${n} in ${(t1 - t0).toFixed(1)} s (${rates[name].toFixed(1)} Hz)`);
}
summary.default_rates_hz = rates;
const servo = gcs.between('SERVO_OUTPUT_RAW', sysid, t0, t1).at(-1).data;
const thrusters = Number(args.thrusters ?? 8);
const pwm = [...Array(thrusters).keys()].map((i) => servo[`servo${i + 1}Raw`]);
check(pwm.every((p) => p >= 1100 && p <= 1900), `SERVO_OUTPUT_RAW servo1..${thrusters} in [1100, 1900] µs: ${pwm.join(' ')}`);

// 3. SET_MESSAGE_INTERVAL: ATTITUDE every 25 ms (40 Hz, four times its default).
check(await gcs.command(sysid, common.MavCmd.SET_MESSAGE_INTERVAL, [30, 25000]) === 0,
  'SET_MESSAGE_INTERVAL ATTITUDE 25000 µs accepted');
t0 = gcs.now();
await sleep(2000);
t1 = gcs.now();
const fast = gcs.between('ATTITUDE', sysid, t0, t1).length / (t1 - t0);
summary.attitude_at_40_hz = fast;
check(fast > 2 * rates.ATTITUDE, `ATTITUDE now ${fast.toFixed(1)} Hz (was ${rates.ATTITUDE.toFixed(1)} Hz)`);
check(await gcs.command(sysid, common.MavCmd.SET_MESSAGE_INTERVAL, [30, 0]) === 0,
  'SET_MESSAGE_INTERVAL ATTITUDE 0 (its default again) accepted');
check(await gcs.command(sysid, common.MavCmd.SET_MESSAGE_INTERVAL, [12345, 1000]) === 2,
  'SET_MESSAGE_INTERVAL of an unknown message id denied (MAV_RESULT_DENIED)');

// 4. REQUEST_MESSAGE SCALED_PRESSURE2: sent at once; its depth is LOCAL_POSITION_NED's z.
let from = gcs.received.length;
check(await gcs.command(sysid, common.MavCmd.REQUEST_MESSAGE, [137]) === 0, 'REQUEST_MESSAGE SCALED_PRESSURE2 accepted');
const pressure = await gcs.waitFor('SCALED_PRESSURE2', { sysid, from, timeout_s: 1 });
const local = await gcs.waitFor('LOCAL_POSITION_NED', { sysid, from, timeout_s: 2 });
const depth = (pressure.data.pressAbs - 1013.25) * 100 / (1025 * 9.80665);
check(Math.abs(depth - Math.max(0, local.data.z)) < 0.05,
  `depth from press_abs ${pressure.data.pressAbs.toFixed(2)} hPa = ${depth.toFixed(3)} m, LOCAL_POSITION_NED z ${local.data.z.toFixed(3)} m`);

// 5. REQUEST_DATA_STREAM: the POSITION group stopped, then back at 5 Hz.
const rds = new common.RequestDataStream();
rds.targetSystem = sysid; rds.targetComponent = 1;
rds.reqStreamId = common.MavDataStream.POSITION; rds.reqMessageRate = 0; rds.startStop = 0;
await gcs.send(sysid, rds);
await sleep(500);
t0 = gcs.now();
await sleep(1500);
t1 = gcs.now();
check(gcs.between('GLOBAL_POSITION_INT', sysid, t0, t1).length === 0 &&
      gcs.between('LOCAL_POSITION_NED', sysid, t0, t1).length === 0,
  'REQUEST_DATA_STREAM POSITION stop: no GLOBAL_POSITION_INT or LOCAL_POSITION_NED for 1.5 s');
rds.reqMessageRate = 5; rds.startStop = 1;
await gcs.send(sysid, rds);
from = gcs.received.length;
await gcs.waitFor('GLOBAL_POSITION_INT', { sysid, from, timeout_s: 2 });
check(true, 'REQUEST_DATA_STREAM POSITION start: GLOBAL_POSITION_INT again');

// 6. The flood. Garbage: random bytes with no magic (0xFD, 0xFE) among them, so each is one
// garbage byte. Bad checksum: a HEARTBEAT frame with its checksum changed, chosen so that no
// byte after its magic is a magic (the parser then counts those as garbage, one by one).
// Oversized: 4000-byte datagrams, above max_datagram_bytes (2048).
const status0 = (await gcs.waitFor('SYS_STATUS', { sysid, from: gcs.received.length, timeout_s: 3 })).data;
const random = (n) => {
  const b = Buffer.alloc(n);
  for (let i = 0; i < n; ++i) { let v = Math.floor(Math.random() * 256); if (v >= 0xfd && v <= 0xfe) v = 0; b[i] = v; }
  return b;
};
const badCrcFrame = () => {
  for (let mode = 1000; ; ++mode) {
    const h = new minimal.Heartbeat();
    Object.assign(h, { type: 6, autopilot: 8, baseMode: 0, customMode: mode, systemStatus: 4, mavlinkVersion: 3 });
    const f = Buffer.from(gcs.frame(h));
    f[f.length - 1] ^= 0x5a;
    if (!f.subarray(1).some((b) => b === 0xfd || b === 0xfe)) return f;
  }
};
const GARBAGE = 500, GARBAGE_BYTES = 50, BAD_CRC = 1500, OVERSIZED = 200;
const bad = badCrcFrame();
const plan = [];
for (let i = 0; i < GARBAGE; ++i) plan.push(random(GARBAGE_BYTES));
for (let i = 0; i < BAD_CRC; ++i) plan.push(bad);
for (let i = 0; i < OVERSIZED; ++i) plan.push(random(4000));
plan.sort(() => Math.random() - 0.5);
const floodStart = gcs.now();
for (let i = 0; i < plan.length; i += 25) {
  await Promise.all(plan.slice(i, i + 25).map((d) => gcs.sendRaw(sysid, d)));
  await sleep(5);
}
const floodEnd = gcs.now();
await sleep(1500);
const status1 = (await gcs.waitFor('SYS_STATUS', { sysid, from: gcs.received.length, timeout_s: 3 })).data;
const d = (k) => status1[k] - status0[k];
const expectGarbage = GARBAGE * GARBAGE_BYTES + BAD_CRC * (bad.length - 1);
summary.flood = {
  datagrams: plan.length, seconds: floodEnd - floodStart,
  bad_crc: d('errorsCount1'), oversized: d('errorsCount2'), garbage_bytes: d('errorsCount4'),
};
check(d('errorsCount1') === BAD_CRC, `bad checksums counted: ${d('errorsCount1')} of ${BAD_CRC}`);
check(d('errorsCount2') === OVERSIZED, `oversized datagrams counted: ${d('errorsCount2')} of ${OVERSIZED}`);
check(d('errorsCount4') === expectGarbage, `garbage bytes counted: ${d('errorsCount4')} of ${expectGarbage}`);
// The streams went on during the flood, and the vehicle still answers.
const during = gcs.between('ATTITUDE', sysid, floodStart, floodEnd);
let gap = 0;
for (let i = 1; i < during.length; ++i) gap = Math.max(gap, during[i].t - during[i - 1].t);
summary.flood.attitude_during = during.length;
summary.flood.attitude_max_gap_s = gap;
check(during.length > 0 && gcs.between('HEARTBEAT', sysid, floodStart, floodEnd + 1.5).length > 0,
  `${during.length} ATTITUDE during the ${(floodEnd - floodStart).toFixed(2)} s flood (largest gap ${(gap * 1000).toFixed(0)} ms), heartbeats on`);
check(await gcs.command(sysid, common.MavCmd.REQUEST_MESSAGE, [1]) === 0, 'after the flood: REQUEST_MESSAGE answered');

// 7. A command for another system is not answered.
const other = new common.CommandLong();
Object.assign(other, { targetSystem: sysid + 1, targetComponent: 1, command: 512, confirmation: 0, _param1: 1 });
from = gcs.received.length;
await gcs.send(sysid, other);
await sleep(700);
check(!gcs.received.slice(from).some((m) => m.name === 'COMMAND_ACK'), `a command for system ${sysid + 1} went unanswered`);

// 8. A mode the vehicle cannot fly is refused and never shows as the current mode.
if (args['refused-mode'] !== undefined) {
  const refused = Number(args['refused-mode']);
  const beat = async (filter) => (await gcs.waitFor('HEARTBEAT', { sysid, from: gcs.received.length, timeout_s: 4, filter })).data;
  check(await gcs.command(sysid, common.MavCmd.COMPONENT_ARM_DISARM, [1]) === 0, 'armed');
  let h = await beat((d) => (d.baseMode & 128) !== 0);
  check(h.customMode === 19, `HEARTBEAT armed (base_mode ${h.baseMode}), custom_mode ${h.customMode} (MANUAL)`);
  from = gcs.received.length;
  check(await gcs.command(sysid, common.MavCmd.DO_SET_MODE, [1, refused]) === 2, `DO_SET_MODE ${refused} denied (MAV_RESULT_DENIED)`);
  const why = await gcs.waitFor('STATUSTEXT', { sysid, from, timeout_s: 3, filter: (d) => d.text.startsWith('Mode change refused') });
  check(true, `STATUSTEXT "${why.data.text}…"`);
  const beats = [];
  for (let i = 0; i < 3; ++i) beats.push(await beat(() => true));
  summary.refused_mode = { mode: refused, heartbeat_custom_modes: beats.map((b) => b.customMode) };
  check(beats.every((b) => b.customMode === 19 && (b.baseMode & 128) !== 0),
    `the next 3 HEARTBEATs: custom_mode ${beats.map((b) => b.customMode).join(' ')} (MANUAL, not ${refused}), armed`);
  check(await gcs.command(sysid, common.MavCmd.DO_SET_MODE, [1, 9]) === 0, 'DO_SET_MODE SURFACE (9) accepted');
  h = await beat((d) => d.customMode === 9);
  check(true, `HEARTBEAT custom_mode ${h.customMode} (SURFACE), as flown`);
  check(await gcs.command(sysid, common.MavCmd.COMPONENT_ARM_DISARM, [0]) === 0, 'disarmed');
  h = await beat((d) => (d.baseMode & 128) === 0);
  check(true, `HEARTBEAT disarmed (base_mode ${h.baseMode})`);
}

if (args.summary) fs.writeFileSync(args.summary, JSON.stringify(summary, null, 2));
console.log(JSON.stringify(summary));
gcs.close();
