// MCAP files from the reference writer (@mcap/core's McapWriter) for this project's reader,
// tweezers-topic and tweezers-replay to read: every topic type of idl/tweezers.idl,
// serialised by Foxglove's OMG IDL serializer from the IDL text itself (not from the
// project's C++), in chunks compressed with zstd and lz4 and uncompressed, with and without
// the summary and indexes, unchunked, and one file cut inside a chunk.
//
//   node write.js OUT_DIR IDL_FILE
//
// Writes OUT_DIR/<name>.mcap and OUT_DIR/expected.json: every message in file order (the
// same in every file: topic, sequence, times, the message as written; a frame's pixels as
// the CRC-32 of its width*height bytes) and, per file, how it was written. A file cut
// short also says where it was cut and how many messages its complete chunks hold.
"use strict";
const fs = require("fs");
const path = require("path");
const { McapWriter } = require("@mcap/core");
const { parseIDL } = require("@foxglove/omgidl-parser");
const { MessageWriter } = require("@foxglove/omgidl-serialization");
const { crc32 } = require("@foxglove/crc");
const zstd = require("@foxglove/wasm-zstd");
const lz4 = require("lz4js");
const { samples } = require("./samples");

const { TOPIC_TYPES: TYPES } = require("./topics");

// The files, as the options McapWriter takes. cut: the fraction of the way into the chunk
// after the last one kept, where the file is cut.
const FILES = [
  { name: "zstd_indexed", compression: "zstd", chunkSize: 64 * 1024 },
  { name: "lz4_indexed", compression: "lz4", chunkSize: 64 * 1024 },
  { name: "none_indexed", compression: "", chunkSize: 64 * 1024 },
  { name: "zstd_no_summary", compression: "zstd", chunkSize: 64 * 1024, summary: false },
  { name: "lz4_no_index", compression: "lz4", chunkSize: 32 * 1024, indexes: false },
  { name: "unchunked", useChunks: false },
  { name: "lz4_cut", compression: "lz4", chunkSize: 16 * 1024, cutAfterChunk: 6 },
];

// Collects what McapWriter writes; position() is where the next write goes.
class MemoryWritable {
  constructor() {
    this.parts = [];
    this.size = 0n;
  }
  async write(buffer) {
    this.parts.push(Buffer.from(buffer));
    this.size += BigInt(buffer.byteLength);
  }
  position() {
    return this.size;
  }
  bytes() {
    return Buffer.concat(this.parts);
  }
}

function compressor(name) {
  if (name === "zstd") return (data) => ({ compression: "zstd", compressedData: zstd.compress(data, 3) });
  if (name === "lz4") return (data) => ({ compression: "lz4", compressedData: lz4.compress(data) });
  return undefined;
}

// JSON with bigints written as plain integers (JSON.stringify refuses them), so that the
// C++ side reads 64-bit values exactly.
function toJson(value) {
  const text = JSON.stringify(value, (k, v) => {
    if (typeof v === "bigint") return `@big:${v}`;
    if (ArrayBuffer.isView(v)) return Array.from(v, (x) => (typeof x === "bigint" ? `@big:${x}` : x));
    return v;
  });
  return text.replace(/"@big:(-?\d+)"/g, "$1");
}

function expectedOf(m) {
  const out = { topic: m.topic, sequence: m.sequence, log_time: m.time, publish_time: m.time };
  if (m.topic === "camera/frame") {
    const { data, ...header } = m.msg;
    out.msg = header;
    out.image_crc32 = crc32(data.subarray(0, header.width * header.height));
  } else {
    out.msg = m.msg;
  }
  return out;
}

async function writeFile(spec, dir, idl, writers, list) {
  const writable = new MemoryWritable();
  const writer = new McapWriter({
    writable,
    useChunks: spec.useChunks ?? true,
    chunkSize: spec.chunkSize,
    compressChunk: compressor(spec.compression),
    useStatistics: spec.summary ?? true,
    useSummaryOffsets: spec.summary ?? true,
    repeatSchemas: spec.summary ?? true,
    repeatChannels: spec.summary ?? true,
    useChunkIndex: (spec.summary ?? true) && (spec.indexes ?? true),
    useMessageIndex: spec.indexes ?? true,
  });
  await writer.start({ profile: "", library: "@mcap/core (tweezers interop test)" });
  const schemaIds = {};
  const channelIds = {};
  for (const [topic, type] of Object.entries(TYPES)) {
    const name = `tweezers::msgs::${type}`;
    schemaIds[type] ??= await writer.registerSchema({ name, encoding: "omgidl", data: Buffer.from(idl) });
    channelIds[topic] = await writer.registerChannel({
      topic, schemaId: schemaIds[type], messageEncoding: "cdr",
      metadata: new Map([["dds_type", name], ["written_by", "@mcap/core"]]),
    });
  }
  // Where each chunk ended and how many messages were in complete chunks by then.
  const flushes = [];
  let written = 0;
  for (const m of list) {
    const before = writable.position();
    await writer.addMessage({
      channelId: channelIds[m.topic], sequence: m.sequence, logTime: BigInt(m.time),
      publishTime: BigInt(m.time), data: writers[TYPES[m.topic]].writeMessage(m.msg),
    });
    written++;
    if (writable.position() !== before) flushes.push({ end: Number(writable.position()), messages: written });
  }
  await writer.end();
  let bytes = writable.bytes();
  const entry = {
    name: spec.name, file: `${spec.name}.mcap`, compression: spec.compression ?? "",
    chunked: spec.useChunks ?? true, summary: spec.summary ?? true, indexes: spec.indexes ?? true,
  };
  if (spec.cutAfterChunk !== undefined) {
    const kept = flushes[spec.cutAfterChunk - 1];
    const next = flushes[spec.cutAfterChunk];
    if (next === undefined) throw new Error(`${spec.name}: fewer than ${spec.cutAfterChunk + 1} chunks`);
    entry.cut_at = Math.floor((kept.end + next.end) / 2);
    entry.readable_messages = kept.messages;
    entry.last_chunk_end = kept.end;
    bytes = bytes.subarray(0, entry.cut_at);
  }
  fs.writeFileSync(path.join(dir, entry.file), bytes);
  return entry;
}

async function main() {
  const [dir, idlFile] = process.argv.slice(2);
  if (!dir || !idlFile) throw new Error("usage: node write.js OUT_DIR IDL_FILE");
  await zstd.isLoaded;
  const idl = fs.readFileSync(idlFile, "utf8");
  const definitions = parseIDL(idl);
  const writers = {};
  for (const type of new Set(Object.values(TYPES))) {
    writers[type] = new MessageWriter(`tweezers::msgs::${type}`, definitions);
  }
  fs.mkdirSync(dir, { recursive: true });
  const list = samples(40);
  const files = [];
  for (const spec of FILES) files.push(await writeFile(spec, dir, idl, writers, list));
  fs.writeFileSync(path.join(dir, "expected.json"), toJson({ messages: list.map(expectedOf), files }));
  console.log(`${files.length} files, ${list.length} messages each, in ${dir}`);
}

main().catch((e) => {
  console.error(`write.js: ${e.stack ?? e}`);
  process.exit(1);
});
