#pragma once
// A sample to and from CDR exactly as Fast DDS puts it on the wire: the PubSubType's
// serialize() (the 4-byte encapsulation header, then the body), which is what ROS 2 and
// Foxglove call the "cdr" message encoding. Both work on caller buffers and allocate
// nothing for plain types.
#include <fastdds/rtps/common/SerializedPayload.h>

#include <cstddef>
#include <cstdint>
#include <exception>

namespace tweezers::record {

// The largest serialised size of the type (encapsulation included).
template <class PST>
std::size_t max_cdr_size() {
  PST type;
  return type.m_typeSize;
}

template <class PST>
bool to_cdr(PST& type, const typename PST::type& sample, std::uint8_t* out, std::size_t cap,
            std::size_t& size) noexcept {
  eprosima::fastrtps::rtps::SerializedPayload_t payload;
  payload.data = out;
  payload.max_size = static_cast<std::uint32_t>(cap);
  bool ok = false;
  try {
    ok = type.serialize(const_cast<typename PST::type*>(&sample), &payload);
  } catch (const std::exception&) {
    ok = false;
  }
  size = payload.length;
  payload.data = nullptr;  // the caller's buffer: not the payload's to free
  return ok;
}

// False (and the sample unspecified) when the bytes are not a valid sample of the type.
template <class PST>
bool from_cdr(PST& type, const std::uint8_t* data, std::size_t size,
              typename PST::type& sample) noexcept {
  eprosima::fastrtps::rtps::SerializedPayload_t payload;
  payload.data = const_cast<std::uint8_t*>(data);
  payload.length = static_cast<std::uint32_t>(size);
  payload.max_size = static_cast<std::uint32_t>(size);
  bool ok = false;
  try {
    ok = size >= 4 && type.deserialize(&payload, &sample);
  } catch (const std::exception&) {
    ok = false;
  }
  payload.data = nullptr;
  return ok;
}

}  // namespace tweezers::record
