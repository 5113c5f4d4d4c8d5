// rov_mavlink's parameters and failsafes from a ground station (node-mavlink): a complete
// parameter download (the count matches and every index arrives), a read by name, a PARAM_SET
// that takes effect and one outside the range that does not, then the GCS failsafe (heartbeats
// stopped: its action, depth hold, within FS_GCS_TIMEOUT + 0.5 s) and the pilot-input failsafe
// (MANUAL_CONTROL stopped: sticks neutral within FS_PILOT_TIMEOUT + 0.5 s), each as STATUSTEXT
// and on the monitor (its log: the dashboard's FAILSAFE row comes from the same
// controller_status fields). Then the HEARTBEAT says what the controller flies, not what the
// link commanded: another writer's pilot sample (rov_inject: stabilize) and a hold (POSHOLD).
// Last, the gamepad's buttons with ArduSub's default functions, each acting once per press.
//   node failsafe_test.mjs --gcs-port P --sysid N --monitor-log FILE --inject 'CMD…' [--summary FILE]
import fs from 'node:fs';
import { execFileSync } from 'node:child_process';
import { GroundStation, check, sleep, common } from './ground_station.mjs';

const args = Object.fromEntries(process.argv.slice(2).reduce((pairs, a, i, all) => {
  if (a.startsWith('--')) pairs.push([a.slice(2), all[i + 1]]);
  return pairs;
}, []));
const sysid = Number(args.sysid ?? 1);
const summary = {};
const inject = (...words) => {
  const [bin, ...opts] = args.inject.split(' ');
  execFileSync(bin, [...opts, ...words], { stdio: ['ignore', 'ignore', 'inherit'], timeout: 20000 });
};
// The monitor's log line containing `text`, waiting up to timeout_s for it.
const monitorSays = async (text, timeout_s = 5) => {
  const deadline = performance.now() + timeout_s * 1000;
  for (;;) {
    const line = fs.readFileSync(args['monitor-log'], 'utf8').split('\n').find((l) => l.includes(text));
    if (line || performance.now() > deadline) return line;
    await sleep(100);
  }
};
const gcs = new GroundStation({ port: Number(args['gcs-port']) });
await gcs.start();
await gcs.waitFor('HEARTBEAT', { sysid, timeout_s: 60 });
gcs.startHeartbeats();

// The parameter download.
let from = gcs.received.length;
const list = new common.ParamRequestList();
Object.assign(list, { targetSystem: sysid, targetComponent: 1 });
await gcs.send(sysid, list);
await sleep(1500);
const values = gcs.received.slice(from).filter((m) => m.name === 'PARAM_VALUE' && m.sysid === sysid).map((m) => m.data);
const count = values[0]?.paramCount ?? 0;
const indices = new Set(values.map((v) => v.paramIndex));
const names = new Map(values.map((v) => [v.paramId, v.paramValue]));
summary.parameters = Object.fromEntries(names);
check(count > 0 && values.every((v) => v.paramCount === count), `PARAM_VALUE param_count ${count} in every reply`);
check(indices.size === count && [...indices].every((i) => i >= 0 && i < count), `every index 0..${count - 1} arrived (${indices.size})`);
for (const name of ['SYSID_MYGCS', 'JS_GAIN_DEFAULT', 'PILOT_SPEED_UP', 'PILOT_SPEED_DN', 'FS_GCS_ENABLE', 'FS_GCS_TIMEOUT', 'FS_PILOT_INPUT', 'FS_PILOT_TIMEOUT']) {
  check(names.has(name), `${name} = ${names.get(name)}`);
}

const read = async (name) => {
  const r = new common.ParamRequestRead();
  Object.assign(r, { targetSystem: sysid, targetComponent: 1, paramId: name, paramIndex: -1 });
  const f = gcs.received.length;
  await gcs.send(sysid, r);
  return (await gcs.waitFor('PARAM_VALUE', { sysid, from: f, timeout_s: 2, filter: (d) => d.paramId === name })).data.paramValue;
};
const set = async (name, value) => {
  const s = new common.ParamSet();
  Object.assign(s, { targetSystem: sysid, targetComponent: 1, paramId: name, paramValue: value, paramType: 9 });
  const f = gcs.received.length;
  await gcs.send(sysid, s);
  return (await gcs.waitFor('PARAM_VALUE', { sysid, from: f, timeout_s: 2, filter: (d) => d.paramId === name })).data.paramValue;
};
check(await read('FS_GCS_TIMEOUT') === names.get('FS_GCS_TIMEOUT'), 'PARAM_REQUEST_READ by name');
const timeout = 2;
check(await set('FS_GCS_ENABLE', 3) === 3, 'PARAM_SET FS_GCS_ENABLE 3 (depth hold)');
check(await set('FS_GCS_TIMEOUT', timeout) === timeout, `PARAM_SET FS_GCS_TIMEOUT ${timeout}`);
check(await set('FS_GCS_ENABLE', 9) === 3, 'PARAM_SET FS_GCS_ENABLE 9 (outside 0..4): refused, still 3');
check(await read('FS_GCS_ENABLE') === 3, 'and read back 3');

// Armed in MANUAL, the heartbeats stop.
check(await gcs.command(sysid, common.MavCmd.COMPONENT_ARM_DISARM, [1]) === 0, 'armed');
await sleep(1500);
gcs.stopHeartbeats();
const lastBeat = gcs.lastHeartbeatSent;  // the last one sent
from = gcs.received.length;
const text = await gcs.waitFor('STATUSTEXT', { sysid, from, timeout_s: timeout + 5, filter: (d) => d.text.startsWith('Lost GCS heartbeat') });
const hb = await gcs.waitFor('HEARTBEAT', { sysid, from, timeout_s: 3, filter: (d) => d.customMode === 2 });
const latency = text.t - lastBeat;
summary.gcs_failsafe = { timeout_s: timeout, after_last_heartbeat_s: latency, text: text.data.text };
check(latency <= timeout + 0.5, `GCS failsafe: "${text.data.text}" ${latency.toFixed(3)} s after the last heartbeat (limit FS_GCS_TIMEOUT + 0.5 = ${timeout + 0.5} s)`);
check(hb.data.systemStatus === 5, `HEARTBEAT custom_mode ${hb.data.customMode} (ALT_HOLD), system_status ${hb.data.systemStatus} (CRITICAL)`);
let said = await monitorSays('failsafe TRIPPED (rov_mavlink: GCS heartbeat lost: depth hold)');
check(said !== undefined, `the monitor shows it: "${said?.trim()}"`);
gcs.startHeartbeats();
await gcs.waitFor('STATUSTEXT', { sysid, from: gcs.received.length, timeout_s: 4, filter: (d) => d.text.startsWith('GCS heartbeat back') });
check(true, 'heartbeats again: "GCS heartbeat back"');
said = await monitorSays('failsafe cleared (rov_mavlink: GCS heartbeat)');
check(said !== undefined, `and the monitor clears it: "${said?.trim()}"`);

// The pilot-input failsafe: sticks for 2 s, then none.
const pilotTimeout = 1;
check(await set('FS_PILOT_TIMEOUT', pilotTimeout) === pilotTimeout, `PARAM_SET FS_PILOT_TIMEOUT ${pilotTimeout}`);
const manual = setInterval(() => {
  const m = new common.ManualControl();
  Object.assign(m, { target: sysid, x: 300, y: 0, z: 500, r: 0, buttons: 0, buttons2: 0, enabledExtensions: 0,
    s: 0, t: 0, aux1: 0, aux2: 0, aux3: 0, aux4: 0, aux5: 0, aux6: 0 });
  gcs.send(sysid, m);
}, 50);
await sleep(2000);
clearInterval(manual);
const lastStick = gcs.now();
const lost = await gcs.waitFor('STATUSTEXT', { sysid, from: gcs.received.length, timeout_s: 5, filter: (d) => d.text.startsWith('Lost manual control') });
summary.pilot_failsafe = { timeout_s: pilotTimeout, after_last_stick_s: lost.t - lastStick, text: lost.data.text };
check(lost.t - lastStick <= pilotTimeout + 0.5, `pilot failsafe: "${lost.data.text}" ${(lost.t - lastStick).toFixed(2)} s after the last MANUAL_CONTROL (limit ${pilotTimeout + 0.5} s)`);
said = await monitorSays('failsafe TRIPPED (rov_mavlink: pilot input lost: sticks neutral)');
check(said !== undefined, `the monitor shows it: "${said?.trim()}"`);

// The HEARTBEAT reports what the controller flies. The link commanded ALT_HOLD (the failsafe's);
// another writer's pilot sample makes the controller fly STABILIZE, and the HEARTBEAT says so;
// a hold (not the pilot's input) shows as POSHOLD, armed: the controller drives the thrusters.
const beat = async (filter, what) => {
  const from = gcs.received.length;
  try {
    return (await gcs.waitFor('HEARTBEAT', { sysid, from, timeout_s: 4, filter })).data;
  } catch (e) {
    check(false, `${what}: ${e.message}`);
    return undefined;
  }
};
inject('pilot', 'stabilize', '--armed');
let flown = await beat((d) => d.customMode === 0, 'STABILIZE from rov_inject');
check(flown && (flown.baseMode & 128) !== 0, `rov_inject's pilot stabilize: HEARTBEAT custom_mode ${flown?.customMode} (STABILIZE, not the link's ALT_HOLD), base_mode ${flown?.baseMode}`);
inject('hold');
flown = await beat((d) => d.customMode === 16, 'POSHOLD from a hold');
check(flown && (flown.baseMode & 128) !== 0, `rov_inject's hold: HEARTBEAT custom_mode ${flown?.customMode} (POSHOLD), base_mode ${flown?.baseMode} (armed)`);

check(await gcs.command(sysid, common.MavCmd.COMPONENT_ARM_DISARM, [0]) === 0, 'disarmed');
flown = await beat((d) => (d.baseMode & 128) === 0, 'disarmed');
check(flown && flown.customMode === 2, `HEARTBEAT after the disarm: base_mode ${flown?.baseMode}, custom_mode ${flown?.customMode} (the link's ALT_HOLD, flown disarmed)`);
// The gamepad's buttons in MANUAL_CONTROL, with ArduSub's default functions: 6 arm, 1 manual,
// 2 depth hold, 3 stabilize, 4 disarm, 11 / 12 gain up / down, 5 shift (11 then trims pitch,
// which rovsim has nothing for). Each acts once per press: a button held for 10 frames is one
// press. BTN15_FUNCTION set to 3 (arm) makes button 15 arm.
// HEARTBEAT at 10 Hz meanwhile, so that each check waits a tenth of a second, not a second.
check(await gcs.command(sysid, common.MavCmd.SET_MESSAGE_INTERVAL, [0, 100000]) === 0, 'SET_MESSAGE_INTERVAL HEARTBEAT 100000 µs');
let buttons = 0;
const pad = setInterval(() => {
  const m = new common.ManualControl();
  Object.assign(m, { target: sysid, x: 0, y: 0, z: 500, r: 0, buttons, buttons2: 0, enabledExtensions: 0,
    s: 0, t: 0, aux1: 0, aux2: 0, aux3: 0, aux4: 0, aux5: 0, aux6: 0 });
  gcs.send(sysid, m);
}, 50);
// Holds `mask` for 10 frames (0.5 s), then releases it for 0.2 s; the STATUSTEXTs meanwhile.
const tap = async (mask) => {
  const from = gcs.received.length;
  buttons = mask;
  await sleep(500);
  buttons = 0;
  await sleep(200);
  return gcs.received.slice(from).filter((m) => m.name === 'STATUSTEXT' && m.sysid === sysid).map((m) => m.data.text);
};
const bit = (n) => 1 << n;
await tap(bit(6));
flown = await beat((d) => (d.baseMode & 128) !== 0, 'armed by button 6');
check(flown !== undefined, `button 6 (arm): HEARTBEAT armed (base_mode ${flown?.baseMode})`);
for (const [button, mode, name] of [[1, 19, 'MANUAL'], [3, 0, 'STABILIZE'], [2, 2, 'ALT_HOLD']]) {
  await tap(bit(button));
  flown = await beat((d) => d.customMode === mode, `${name} by button ${button}`);
  check(flown !== undefined, `button ${button}: HEARTBEAT custom_mode ${flown?.customMode} (${name})`);
}
const gains = [];
for (const mask of [bit(11), bit(11), bit(12), bit(5) | bit(11)]) gains.push((await tap(mask)).filter((t) => t.startsWith('Gain is')));
summary.gain_buttons = gains;
check(gains[0].length === 1 && gains[0][0] === 'Gain is 75%', `button 11 held 10 frames (gain inc, from 50 %): ${JSON.stringify(gains[0])}, once`);
check(gains[1].length === 1 && gains[1][0] === 'Gain is 100%', `again: ${JSON.stringify(gains[1])}`);
check(gains[2].length === 1 && gains[2][0] === 'Gain is 75%', `button 12 (gain dec): ${JSON.stringify(gains[2])}`);
check(gains[3].length === 0, `shift (5) + 11: its shift function (trim pitch), no gain step: ${JSON.stringify(gains[3])}`);
await tap(bit(4));
flown = await beat((d) => (d.baseMode & 128) === 0, 'disarmed by button 4');
check(flown !== undefined, `button 4 (disarm): HEARTBEAT disarmed (base_mode ${flown?.baseMode})`);
check(await set('BTN15_FUNCTION', 3) === 3, 'PARAM_SET BTN15_FUNCTION 3 (arm)');
await tap(bit(15));
flown = await beat((d) => (d.baseMode & 128) !== 0, 'armed by button 15');
check(flown !== undefined, `button 15: HEARTBEAT armed (base_mode ${flown?.baseMode})`);
await tap(bit(4));
flown = await beat((d) => (d.baseMode & 128) === 0, 'disarmed by button 4');
check(flown !== undefined, 'button 4: disarmed again');
clearInterval(pad);

if (args.summary) fs.writeFileSync(args.summary, JSON.stringify(summary, null, 2));
console.log(JSON.stringify(summary));
gcs.close();
