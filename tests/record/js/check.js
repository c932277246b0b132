// The independent check of a tweezers-record file: the reference MCAP reader
// (@mcap/core, with @mcap/support's zstd/lz4 decompressors) opens it indexed and as a
// stream, and this script verifies every schema, channel and message, the chunk, data
// section and summary CRCs, and that the CDR payloads decode to what the publisher sent.
//
//   node check.js FILE.mcap EXPECTED.json IDL_FILE [crc|nocrc]
//
// crc (the default): the chunk and data section CRCs must be there and match; nocrc (a
// recording without --crc): they must be 0, which MCAP defines as "not computed", and the
// reference reader must still read every message.
//
// Exit 0 and "N passed, 0 failed" when every check holds; 1 otherwise, naming each failure.
"use strict";
const fs = require("fs");
const { McapIndexedReader, McapStreamReader } = require("@mcap/core");
const { loadDecompressHandlers } = require("@mcap/support");
const { crc32 } = require("@foxglove/crc");
const { decoders } = require("./cdr");

let passed = 0;
const failures = [];
function check(ok, what) {
  if (ok) passed++;
  else failures.push(what);
}

const { TOPIC_TYPES } = require("./topics");

function checkSchemasAndChannels(reader, idl) {
  check(reader.schemasById.size > 0, "the file has schemas");
  for (const [id, s] of reader.schemasById) {
    check(s.encoding === "omgidl", `schema ${id} encoding omgidl (is ${s.encoding})`);
    check(Buffer.from(s.data).toString("utf8") === idl, `schema ${id} data is the project's IDL`);
    const short = s.name.replace(/^tweezers::msgs::/, "");
    check(s.name.startsWith("tweezers::msgs::") && idl.includes(`struct ${short} {`),
          `schema ${id} names an IDL struct (${s.name})`);
  }
  for (const [id, c] of reader.channelsById) {
    const type = TOPIC_TYPES[c.topic];
    check(type !== undefined, `channel ${id} is a known topic (${c.topic})`);
    check(c.messageEncoding === "cdr", `channel ${c.topic} message encoding cdr`);
    const s = reader.schemasById.get(c.schemaId);
    check(s !== undefined && s.name === `tweezers::msgs::${type}`,
          `channel ${c.topic} schema is tweezers::msgs::${type}`);
    check(c.metadata.get("dds_type") === `tweezers::msgs::${type}`, `channel ${c.topic} dds_type`);
  }
}

function u32At(bytes, at) {
  return new DataView(bytes.buffer, bytes.byteOffset + at, 4).getUint32(0, true);
}

function checkDataCrc(bytes, reader, crcs) {
  const dataEnd = Number(reader.footer.summaryStart) - 13;
  check(bytes[dataEnd] === 0x0f, "a DataEnd record precedes the summary");
  check(reader.footer.summaryCrc !== 0, "the Footer carries a summary CRC (checked on open)");
  if (crcs === "nocrc") {
    check(u32At(bytes, dataEnd + 9) === 0, "DataEnd's CRC is 0 (not computed)");
    for (const ci of reader.chunkIndexes) {
      // Chunk: opcode, length, start, end, uncompressed size, then the CRC.
      const crc = u32At(bytes, Number(ci.chunkStartOffset) + 9 + 24);
      check(crc === 0, `chunk at ${ci.chunkStartOffset}: CRC is 0 (not computed), is ${crc}`);
    }
    return;
  }
  check(reader.dataSectionCrc !== undefined, "DataEnd carries a data section CRC");
  const crc = crc32(bytes.subarray(0, dataEnd));
  check(crc === reader.dataSectionCrc,
        `data section CRC ${crc} matches DataEnd's ${reader.dataSectionCrc}`);
  for (const ci of reader.chunkIndexes) {
    const c = u32At(bytes, Number(ci.chunkStartOffset) + 9 + 24);
    check(c !== 0, `chunk at ${ci.chunkStartOffset} carries a CRC (checked on read)`);
  }
}

// Compares one decoded message with what was sent; `stamp` is its hop's own stamp.
function checkMessage(topic, msg, decoded, sent) {
  const where = `${topic} #${msg.sequence}`;
  check(msg.logTime === decoded.stamp, `${where}: log time is the message's own stamp`);
  check(msg.publishTime === decoded.stamp, `${where}: publish time is the message's own stamp`);
  if (sent === undefined) return check(false, `${where}: recorded but never sent`);
  for (const [k, v] of Object.entries(sent)) {
    const got = decoded.fields[k];
    const same = typeof got === "bigint" ? got === BigInt(v) : got === v;
    check(same, `${where}: ${k} is ${v} (decoded ${got})`);
  }
}

async function main() {
  const [file, expectedFile, idlFile, crcs = "crc"] = process.argv.slice(2);
  if (crcs !== "crc" && crcs !== "nocrc") throw new Error(`4th argument '${crcs}': crc or nocrc`);
  const bytes = new Uint8Array(fs.readFileSync(file));
  const expected = JSON.parse(fs.readFileSync(expectedFile, "utf8"));
  const idl = fs.readFileSync(idlFile, "utf8");
  const decompressHandlers = await loadDecompressHandlers();
  const readable = {
    size: async () => BigInt(bytes.length),
    read: async (offset, length) => bytes.subarray(Number(offset), Number(offset + length)),
  };
  const reader = await McapIndexedReader.Initialize({ readable, decompressHandlers });
  checkSchemasAndChannels(reader, idl);
  checkDataCrc(bytes, reader, crcs);

  const counts = new Map();
  const seen = new Map();
  for await (const msg of reader.readMessages({ validateCrcs: true })) {
    const topic = reader.channelsById.get(msg.channelId).topic;
    counts.set(msg.channelId, (counts.get(msg.channelId) ?? 0n) + 1n);
    const decode = decoders[TOPIC_TYPES[topic]];
    if (decode === undefined) continue;  // a topic the publisher does not send
    let decoded;
    try {
      decoded = decode(msg.data);
    } catch (e) {
      check(false, `${topic} #${msg.sequence}: CDR does not decode: ${e.message}`);
      continue;
    }
    const sentList = expected[topic] ?? [];
    const sent = sentList.find((s) => BigInt(s.key) === decoded.key);
    checkMessage(topic, msg, decoded, sent === undefined ? undefined : sent.fields);
    seen.set(topic, (seen.get(topic) ?? 0) + 1);
  }
  // Best effort (an observer's QoS) may lose a sample on a loaded machine: every recorded
  // message must be one that was sent, and nearly every sent one must be there.
  for (const [topic, sentList] of Object.entries(expected)) {
    const n = seen.get(topic) ?? 0;
    check(n <= sentList.length && n >= Math.floor(sentList.length * 0.95),
          `${topic}: ${sentList.length} sent, ${n} recorded`);
    console.log(`${topic}: ${sentList.length} sent, ${n} recorded`);
  }
  const stats = reader.statistics;
  check(stats !== undefined, "the summary has a Statistics record");
  let total = 0n;
  for (const [id, n] of counts) {
    total += n;
    check(stats.channelMessageCounts.get(id) === n, `Statistics count of channel ${id} is ${n}`);
  }
  check(stats.messageCount === total, `Statistics message count ${stats.messageCount} = ${total}`);
  check(stats.chunkCount === reader.chunkIndexes.length, "one ChunkIndex per chunk");

  // The same file read as a stream: every record in file order, chunk CRCs checked.
  const stream = new McapStreamReader({ decompressHandlers, validateCrcs: true });
  stream.append(bytes);
  let streamed = 0n;
  let rec;
  let sawFooter = false;
  while ((rec = stream.nextRecord())) {
    if (rec.type === "Message") streamed++;
    if (rec.type === "Footer") sawFooter = true;
  }
  check(stream.done() && sawFooter, "the stream reader reaches the Footer and the end magic");
  check(streamed === total, `stream reader sees ${streamed} messages, indexed ${total}`);

  for (const f of failures.slice(0, 40)) console.log(`FAIL: ${f}`);
  console.log(`${passed} passed, ${failures.length} failed`);
  process.exit(failures.length === 0 ? 0 : 1);
}

main().catch((e) => {
  console.log(`FAIL: ${e.stack ?? e}`);
  console.log(`${passed} passed, ${failures.length + 1} failed`);
  process.exit(1);
});
