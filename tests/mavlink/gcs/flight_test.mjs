// Flying rov_mavlink from a ground station (node-mavlink), as a pilot in QGroundControl would:
// arm, ALT_HOLD under the scenario's disturbance (depth held within 0.05 m for 20 s), 50 %
// forward stick in still water (the surge speed within 10 % of the steady speed for that thrust,
// computed here from the vehicle file), POSHOLD under the current (position within 0.1 m and
// heading within 2° for 30 s), disarm (every thruster commanded 1500 µs, zero thrust), and a
// mode the vehicle cannot fly refused.
//   node flight_test.mjs --gcs-port P --sysid N --vehicle FILE --inject 'CMD…' --summary FILE
// --inject: how to run rov_inject against the loop (e.g. "/path/rov_inject --domain 38").
import fs from 'node:fs';
import { execFileSync } from 'node:child_process';
import YAML from 'yaml';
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

// The vehicle file's surge: the thrusters' reach on surge (each at whichever limit adds most, as
// ThrusterLayout::max_wrench), which a full stick commands; the allocator's least-thrust split of
// a surge force X, f_i = X d_xi / Σ d_xj² (the least-norm solution of the surge row, exact when it
// leaves the other axes at zero, as the symmetric layout does: checked below); what each thruster
// then delivers, by its curve (thruster_dynamics forward / reverse, linear between the points);
// and X_u, X_|u|u for the steady speed.
const vehicle = YAML.parse(fs.readFileSync(args.vehicle, 'utf8'));
const unit = (d) => d.map((c) => c / Math.hypot(...d));
const dirs = vehicle.thrusters.map((t) => unit(t.direction));
let surgeForward = 0, surgeReverse = 0;
vehicle.thrusters.forEach((t, i) => {
  const dx = dirs[i][0];
  surgeForward += dx > 0 ? dx * t.max_forward_n : -dx * t.max_reverse_n;
  surgeReverse += dx > 0 ? dx * t.max_reverse_n : -dx * t.max_forward_n;
});
const surgeReach = Math.max(surgeForward, surgeReverse);
const curve = (points, c) => {
  const p = [{ command_n: 0, thrust_n: 0 }, ...points];
  for (let i = 1; i < p.length; ++i) {
    if (c <= p[i].command_n) {
      const a = p[i - 1], b = p[i];
      return a.thrust_n + (c - a.command_n) / (b.command_n - a.command_n) * (b.thrust_n - a.thrust_n);
    }
  }
  return p.at(-1).thrust_n;
};
const dynamics = vehicle.thruster_dynamics ?? {};
const delivered = (command) => {
  if (command >= 0) return dynamics.forward ? curve(dynamics.forward, command) : command;
  return -(dynamics.reverse ? curve(dynamics.reverse, -command) : -command);
};
const surgeDelivered = (x) => {
  const sum = dirs.reduce((a, d) => a + d[0] * d[0], 0);
  const f = dirs.map((d) => x * d[0] / sum);
  const sway = f.reduce((a, fi, i) => a + fi * dirs[i][1], 0);
  const yaw = f.reduce((a, fi, i) => {
    const r = vehicle.thrusters[i].position, d = dirs[i];
    return a + fi * (r[0] * d[1] - r[1] * d[0]);
  }, 0);
  check(Math.abs(sway) < 1e-6 && Math.abs(yaw) < 1e-6, `the surge split leaves sway ${sway.toExponential(1)} N, yaw ${yaw.toExponential(1)} N·m`);
  return f.reduce((a, fi, i) => a + delivered(fi) * dirs[i][0], 0);
};
const Xu = -vehicle.linear_damping[0], Xuu = -vehicle.quadratic_damping[0];

const gcs = new GroundStation({ port: Number(args['gcs-port']) });
await gcs.start();
await gcs.waitFor('HEARTBEAT', { sysid, timeout_s: 60 });
await gcs.waitFor('ATTITUDE', { sysid, timeout_s: 60 });
gcs.startHeartbeats();
// Telemetry fast enough to judge a hold: LOCAL_POSITION_NED and ATTITUDE at 20 Hz, servo at 50.
await gcs.command(sysid, common.MavCmd.SET_MESSAGE_INTERVAL, [32, 50000]);
await gcs.command(sysid, common.MavCmd.SET_MESSAGE_INTERVAL, [30, 50000]);
await gcs.command(sysid, common.MavCmd.SET_MESSAGE_INTERVAL, [36, 20000]);

// The sticks, as QGroundControl sends a gamepad's: MANUAL_CONTROL at 20 Hz.
const sticks = { x: 0, y: 0, z: 500, r: 0 };
const manual = setInterval(() => {
  const m = new common.ManualControl();
  Object.assign(m, { target: sysid, buttons: 0, buttons2: 0, enabledExtensions: 0, s: 0, t: 0,
    aux1: 0, aux2: 0, aux3: 0, aux4: 0, aux5: 0, aux6: 0 }, sticks);
  gcs.send(sysid, m);
}, 50);
const heartbeat = async (filter) => (await gcs.waitFor('HEARTBEAT', { sysid, from: gcs.received.length, timeout_s: 3, filter })).data;

// Disarmed at start: every thruster at 1500 µs.
let servo = (await gcs.waitFor('SERVO_OUTPUT_RAW', { sysid, from: gcs.received.length })).data;
const pwms = (s) => vehicle.thrusters.map((_, i) => s[`servo${i + 1}Raw`]);
check(pwms(servo).every((p) => p === 1500), `disarmed: SERVO_OUTPUT_RAW ${pwms(servo).join(' ')}`);

// A mode the vehicle does not fly: ACRO (1) denied.
check(await gcs.command(sysid, common.MavCmd.DO_SET_MODE, [1, 1]) === 2, 'DO_SET_MODE ACRO denied (MAV_RESULT_DENIED)');
let refusedBeat = await heartbeat(() => true);
check(refusedBeat.customMode === 19, `and the HEARTBEAT still says MANUAL (custom_mode ${refusedBeat.customMode})`);

// Arm, ALT_HOLD via DO_SET_MODE.
check(await gcs.command(sysid, common.MavCmd.COMPONENT_ARM_DISARM, [1]) === 0, 'arm accepted');
check(await gcs.command(sysid, common.MavCmd.DO_SET_MODE, [1, 2]) === 0, 'DO_SET_MODE ALT_HOLD accepted');
let hb = await heartbeat((d) => d.customMode === 2);
check((hb.baseMode & 128) !== 0 && hb.customMode === 2, `HEARTBEAT armed (base_mode ${hb.baseMode}), custom_mode ${hb.customMode} = ALT_HOLD`);

// ALT_HOLD under the scenario's disturbance (medium: force and current): 5 s to settle, then
// the depth's largest excursion over 20 s.
await sleep(5000);
const depthDuring = async (seconds) => {
  const t0 = gcs.now();
  await sleep(seconds * 1000);
  return gcs.between('LOCAL_POSITION_NED', sysid, t0, gcs.now()).map((m) => m.data);
};
let samples = await depthDuring(20);
const z0 = samples[0].z;
const depthError = Math.max(...samples.map((s) => Math.abs(s.z - z0)));
summary.alt_hold = { samples: samples.length, depth_m: z0, max_depth_error_m: depthError };
check(samples.length > 100 && depthError <= 0.05,
  `ALT_HOLD: depth ${z0.toFixed(3)} m held within ${(depthError * 1000).toFixed(1)} mm over 20 s (${samples.length} samples; limit 50 mm)`);

// 50 % forward stick for 10 s in still water (rov_inject: no force, no current), still ALT_HOLD:
// the surge force is gain × dead-zoned stick × the surge reach; the steady speed solves
// X = X_u u + X_|u|u u².
inject('preset', 'none');
inject('current', '0', '0');
await sleep(3000);
sticks.x = 500;
const t0 = gcs.now();
await sleep(10000);
const last = gcs.between('LOCAL_POSITION_NED', sysid, gcs.now() - 2, gcs.now()).map((m) => m.data);
const att = gcs.between('ATTITUDE', sysid, gcs.now() - 2, gcs.now()).map((m) => m.data);
sticks.x = 0;
const deadZone = Number(args['dead-zone'] ?? 0.05), gain = Number(args.gain ?? 0.5);
const demand = gain * (0.5 - deadZone) / (1 - deadZone);
const command = demand * surgeReach;
const force = surgeDelivered(command);
const steady = (-Xu + Math.sqrt(Xu * Xu + 4 * Xuu * force)) / (2 * Xuu);
// surge u = the NED velocity along the heading
const surge = last.map((s, i) => {
  const yaw = att[Math.min(i, att.length - 1)].yaw;
  return s.vx * Math.cos(yaw) + s.vy * Math.sin(yaw);
});
const u = surge.reduce((a, b) => a + b, 0) / surge.length;
summary.forward_stick = { demand, command_n: command, delivered_n: force, steady_m_s: steady, measured_m_s: u, seconds: gcs.now() - t0 };
check(Math.abs(u - steady) <= 0.1 * steady,
  `50 % forward stick: surge ${u.toFixed(3)} m/s over the last 2 s, steady ${steady.toFixed(3)} m/s for ${command.toFixed(1)} N commanded, ${force.toFixed(1)} N delivered (${(100 * (u - steady) / steady).toFixed(1)} %)`);

// POSHOLD under the current (the scenario's model again): 5 s to settle, then 30 s.
inject('current', 'model');
inject('preset', 'medium');
check(await gcs.command(sysid, common.MavCmd.DO_SET_MODE, [1, 16]) === 0, 'DO_SET_MODE POSHOLD accepted');
await sleep(8000);
const tp = gcs.now();
await sleep(30000);
const pos = gcs.between('LOCAL_POSITION_NED', sysid, tp, gcs.now()).map((m) => m.data);
const yaw = gcs.between('ATTITUDE', sysid, tp, gcs.now()).map((m) => m.data.yaw);
const p0 = pos[0];
const posError = Math.max(...pos.map((s) => Math.hypot(s.x - p0.x, s.y - p0.y, s.z - p0.z)));
const wrap = (a) => Math.atan2(Math.sin(a), Math.cos(a));
const yawError = Math.max(...yaw.map((y) => Math.abs(wrap(y - yaw[0])))) * 180 / Math.PI;
summary.poshold = { samples: pos.length, max_position_error_m: posError, max_heading_error_deg: yawError };
check(pos.length > 100 && posError <= 0.1, `POSHOLD: position within ${(posError * 1000).toFixed(1)} mm over 30 s (limit 100 mm)`);
check(yaw.length > 100 && yawError <= 2, `POSHOLD: heading within ${yawError.toFixed(3)} deg over 30 s (limit 2 deg)`);

// Disarm: every thruster commanded to zero (1500 µs).
check(await gcs.command(sysid, common.MavCmd.COMPONENT_ARM_DISARM, [0]) === 0, 'disarm accepted');
const td = gcs.now();
servo = await gcs.waitFor('SERVO_OUTPUT_RAW', { sysid, from: gcs.received.length, timeout_s: 3,
  filter: (d) => pwms(d).every((p) => p === 1500) });
summary.disarm_to_zero_s = servo.t - td;
check(true, `disarmed: every thruster at 1500 µs ${((servo.t - td) * 1000).toFixed(0)} ms after the acknowledgement`);
await sleep(500);
const after = gcs.between('SERVO_OUTPUT_RAW', sysid, servo.t, gcs.now()).map((m) => m.data);
check(after.length > 0 && after.every((s) => pwms(s).every((p) => p === 1500)), `and stays there (${after.length} samples)`);
hb = await heartbeat(() => true);
check((hb.baseMode & 128) === 0, `HEARTBEAT disarmed (base_mode ${hb.baseMode})`);

clearInterval(manual);
if (args.summary) fs.writeFileSync(args.summary, JSON.stringify(summary, null, 2));
console.log(JSON.stringify(summary));
gcs.close();
