// Known samples of every topic type, as a short pipeline run would send them: per frame a
// joint state, the frame, its features, a command, a servo status and the ground truth,
// with a trial start and stop, diagnostics and an e-stop in between. The values reach
// every kind of field: 64-bit integers past 2^53, negative and fractional doubles, floats
// (exactly representable, as a float32 field holds them), enums, bounded strings and
// sequences, and arrays whose entries past `count` are not zero.
"use strict";

const FRAME_BYTES = 1310720;
const BASE_NS = 9007199254740993n;  // 2^53 + 1: a double would lose it
const PERIOD_NS = 2000000n;  // 500 fps

function trace(k, t) {
  return {
    frame_seq: BigInt(k + 1), exposure_ns: t - 900000n, frame_pub_ns: t,
    features_pub_ns: t + 310000n, command_pub_ns: t + 455000n, applied_ns: t + 1000001n,
  };
}

function point(k, valid, scale) {
  return {
    valid, quality: Math.fround(0.125 * (k % 8)), position_sd_px: Math.fround(0.03125 * (k + 1)),
    u: 640.5 + k * scale, v: -12.25 - k / 3, du: 1e-9 * k, dv: -123456.789 + k,
  };
}

function pixels(k, width, height) {
  const data = new Uint8Array(FRAME_BYTES);
  for (let i = 0; i < width * height; i++) data[i] = (k * 31 + i * 7 + (i >> 6)) & 255;
  return data;
}

function doubles(n, f) {
  return Float64Array.from({ length: n }, (_, i) => f(i));
}

function perFrame(k, t) {
  const tr = trace(k, t);
  const count = 7 + (k % 10);  // some arrays hold entries past count
  const width = 64 + k, height = 48;
  return [
    ["hand/joint_state", {
      last_applied: trace(k - 1, t - PERIOD_NS), seq: BigInt(k + 1), stamp_ns: t - 1000n,
      model_hash: 0xdeadbeef - k, count, q: doubles(16, (i) => 0.1 * i - k / 7),
      qdot: doubles(16, (i) => -0.01 * i * k), effort: doubles(16, (i) => 1e-3 * (i + k)),
      grip_opening: 0.0015 + k * 1e-5, grip_force: -0.5 * k, passive_angle: Math.PI / (k + 2),
    }],
    ["camera/frame", {
      trace: tr, trial_id: 18446744073709551615n - BigInt(k), exposure_us: 750 + k, width, height,
      roi_x: 32 * k, roi_y: 17, sensor_width: 1280, sensor_height: 1024, data: pixels(k, width, height),
    }],
    ["vision/features", {
      trace: tr, target: point(k, true, 0.5), tip: point(k, k % 3 !== 0, -1.5),
      target_radius_px: Math.fround(11.5 + k / 4), processing_ns: 250000 + k, tracker_seq: BigInt(k + 2),
    }],
    ["hand/joint_command", {
      trace: tr, incarnation: 0x1234567890abcdefn, seq: BigInt(k + 1), model_hash: 0xdeadbeef - k,
      count, mode: k % 3, qdot_d: doubles(16, (i) => 0.02 * (i - k)), q_d: doubles(16, (i) => -i / 9),
      grip_force: 0.25 * k, close: k > 30, tail_pad: new Uint8Array(7),
    }],
    ["servo/status", {
      trace: tr, trial_id: 42n, stamp_ns: t + 456000n, strategy: k % 4, phase: 1 + (k % 2),
      contact: k % 3, grasp: k % 6, error_u: -3.5 + k, error_v: 2.75 / (k + 1), gain: 0.8,
      damping: k % 5 === 0 ? 0 : 1e-4, min_singular_value: 0.003 * (k + 1), grip_force: 0.1 * k,
      stale_features: k % 2, saturated: 4294967295 - k, reason: k % 5 === 4 ? `lost tip at ${k}` : "",
    }],
    ["sim/ground_truth", {
      trial_id: 42n, seed: 123456789012345678n, step: BigInt(k * 10), frame_seq: BigInt(k + 1),
      sim_time: k * 0.002, target_pos: { x: 0.1, y: -0.2 * k, z: 0.003 },
      target_vel: { x: 0, y: 1e-3, z: -k }, tip_pos: { x: k / 11, y: 0.5, z: -0.75 },
      tip_vel: { x: -1, y: 2, z: 3.125 }, target_visible: k % 4 !== 3, target_u: 640.25 - k,
      target_v: 512.5 + k, tip_u: 100.125, tip_v: -7.5, passive_angle: -0.01 * k, passive_rate: 0.5,
      contact: (k + 1) % 3, tip_on_table: k % 2 === 1, grip_force: 0.05 * k, tip_gap: 0.0012,
      outcome: k % 7, first_visible_time: k < 3 ? -1 : 0.004, outcome_time: -1,
    }],
  ];
}

function diagnostics(k, t) {
  return {
    node: `tracker-${k}`, stamp_ns: t, loop_iterations: BigInt(k) * 1000003n, loop_overruns: BigInt(k % 3),
    loop_period_us: 2000.5, loop_lateness_p99_us: 12.25 + k, loop_lateness_max_us: 99.5,
    loop_lateness_buckets: BigUint64Array.from({ length: 12 }, (_, i) => BigInt(i * k)),
    loop_lateness_sum_s: 0.001 * k,
    topics: Array.from({ length: 1 + (k % 3) }, (_, i) => ({
      topic: `topic/${i}`, samples: 100 * i + k, deadline_missed: i, liveliness_lost: 0,
      liveliness_changes: k % 2, samples_lost: 3 * i, malformed: i === 2 ? 1 : 0,
    })),
    counters: [{ name: "frames_in", value: BigInt(k) * 7n }, { name: "dropped", value: 0n }],
  };
}

function trial(command, t) {
  return { trial_id: 42n, command, scenario: "plane_grasp", seed: 123456789012345678n, stamp_ns: t };
}

// frames: how many frames (each brings six messages). Returns [{topic, sequence, time, msg}].
function samples(frames) {
  const out = [];
  const seq = {};
  let t = BASE_NS;
  const add = (topic, msg, time) => {
    seq[topic] = (seq[topic] ?? 0) + 1;
    out.push({ topic, sequence: seq[topic], time, msg });
  };
  add("system/trial", trial(0, t - PERIOD_NS), t - PERIOD_NS);
  for (let k = 0; k < frames; k++) {
    perFrame(k, t).forEach(([topic, msg], i) => add(topic, msg, t + BigInt(i) * 1000n));
    if (k % 10 === 0) add("system/diagnostics", diagnostics(k, t + 9000n), t + 9000n);
    if (k === frames / 2) {
      add("hand/estop", { engage: true, seq: 1n, stamp_ns: t + 9500n, source: "interop test",
                          reason: "a reason of some length, up to 128 characters" }, t + 9500n);
    }
    t += PERIOD_NS;
  }
  add("system/trial", trial(1, t), t);
  return out;
}

module.exports = { samples };
