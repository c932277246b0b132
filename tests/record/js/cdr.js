// A small CDR (XCDR1, little endian, as Fast DDS 2.9 writes it) decoder for the fields the
// check compares. Alignment is relative to the body, after the 4-byte encapsulation
// header; 8-byte types align to 8. Written from the OMG CDR rules and idl/tweezers.idl,
// not from the project's C++.
"use strict";
const { crc32 } = require("@foxglove/crc");

class Cdr {
  constructor(bytes) {
    if (bytes.length < 4) throw new Error("shorter than the encapsulation header");
    if (bytes[0] !== 0x00 || bytes[1] !== 0x01) {
      throw new Error(`encapsulation ${bytes[0]},${bytes[1]} is not CDR_LE (0,1)`);
    }
    this.bytes = bytes;
    this.view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
    this.at = 4;
  }
  align(n) {
    const rel = this.at - 4;
    this.at = 4 + Math.ceil(rel / n) * n;
  }
  need(n) {
    if (this.at + n > this.bytes.length) throw new Error(`runs past the end at ${this.at}`);
  }
  u8() { this.need(1); return this.view.getUint8(this.at++); }
  bool() { return this.u8() !== 0; }
  u16() { this.align(2); this.need(2); const v = this.view.getUint16(this.at, true); this.at += 2; return v; }
  u32() { this.align(4); this.need(4); const v = this.view.getUint32(this.at, true); this.at += 4; return v; }
  f32() { this.align(4); this.need(4); const v = this.view.getFloat32(this.at, true); this.at += 4; return v; }
  u64() { this.align(8); this.need(8); const v = this.view.getBigUint64(this.at, true); this.at += 8; return v; }
  f64() { this.align(8); this.need(8); const v = this.view.getFloat64(this.at, true); this.at += 8; return v; }
  str() {
    const n = this.u32();  // includes the terminating NUL
    this.need(n);
    const s = Buffer.from(this.bytes.subarray(this.at, this.at + Math.max(0, n - 1))).toString("utf8");
    this.at += n;
    return s;
  }
  octets(n) { this.need(n); const v = this.bytes.subarray(this.at, this.at + n); this.at += n; return v; }
  f64s(n) { const out = []; for (let i = 0; i < n; i++) out.push(this.f64()); return out; }
}

function trace(c) {
  return {
    frame_seq: c.u64(), exposure_ns: c.u64(), frame_pub_ns: c.u64(),
    features_pub_ns: c.u64(), command_pub_ns: c.u64(), applied_ns: c.u64(),
  };
}

function imagePoint(c) {
  return { valid: c.bool(), quality: c.f32(), position_sd_px: c.f32(), u: c.f64(), v: c.f64(),
           du: c.f64(), dv: c.f64() };
}

const FRAME_BYTES = 1310720;

const decoders = {
  Frame(bytes) {
    const c = new Cdr(bytes);
    const t = trace(c);
    const trial_id = c.u64();
    const exposure_us = c.u32();
    const width = c.u16(), height = c.u16(), roi_x = c.u16(), roi_y = c.u16();
    const sensor_width = c.u16(), sensor_height = c.u16();
    const data = c.octets(FRAME_BYTES);
    const image_crc32 = crc32(data.subarray(0, width * height));
    return {
      key: t.frame_seq, stamp: t.frame_pub_ns,
      fields: { ...t, trial_id, exposure_us, width, height, roi_x, roi_y, sensor_width,
                sensor_height, image_crc32 },
    };
  },
  Features(bytes) {
    const c = new Cdr(bytes);
    const t = trace(c);
    const target = imagePoint(c), tip = imagePoint(c);
    const target_radius_px = c.f32(), processing_ns = c.u32(), tracker_seq = c.u64();
    return {
      key: t.frame_seq, stamp: t.features_pub_ns,
      fields: { ...t, target_valid: target.valid, target_u: target.u, target_v: target.v,
                target_du: target.du, target_position_sd_px: target.position_sd_px,
                tip_valid: tip.valid, tip_u: tip.u, tip_dv: tip.dv,
                tip_position_sd_px: tip.position_sd_px, target_radius_px, processing_ns, tracker_seq },
    };
  },
  JointState(bytes) {
    const c = new Cdr(bytes);
    const last = trace(c);
    const seq = c.u64(), stamp_ns = c.u64(), model_hash = c.u32(), count = c.u16();
    const q = c.f64s(16), qdot = c.f64s(16);
    c.f64s(16);  // effort
    const grip_opening = c.f64(), grip_force = c.f64(), passive_angle = c.f64();
    return {
      key: seq, stamp: stamp_ns,
      fields: { seq, stamp_ns, model_hash, count, applied_frame_seq: last.frame_seq, q0: q[0],
                q9: q[9], qdot3: qdot[3], grip_opening, grip_force, passive_angle },
    };
  },
  JointCommand(bytes) {
    const c = new Cdr(bytes);
    const t = trace(c);
    const incarnation = c.u64(), seq = c.u64(), model_hash = c.u32(), count = c.u16();
    const mode = c.u32();
    const qdot_d = c.f64s(16), q_d = c.f64s(16);
    const grip_force = c.f64(), close = c.bool();
    return {
      key: seq, stamp: t.command_pub_ns,
      fields: { incarnation, seq, frame_seq: t.frame_seq, command_pub_ns: t.command_pub_ns, model_hash, count,
                mode, qdot_d0: qdot_d[0], qdot_d15: qdot_d[15], q_d7: q_d[7], grip_force, close },
    };
  },
  TrialControl(bytes) {
    const c = new Cdr(bytes);
    const trial_id = c.u64(), command = c.u32(), scenario = c.str(), seed = c.u64();
    const stamp_ns = c.u64();
    return { key: trial_id, stamp: stamp_ns, fields: { trial_id, command, scenario, seed, stamp_ns } };
  },
};

module.exports = { Cdr, decoders };
