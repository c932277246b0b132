#include "common/json.hpp"

#include <cmath>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <vector>

namespace tweezers::common {

using Json = nlohmann::ordered_json;

struct JsonWriter::Impl {
  Json root;
  bool has_root = false;
  // The containers still open, innermost last. Each points into its parent, which gets no
  // new member while its child is open, so the pointers stay valid.
  std::vector<Json*> open;
  std::optional<std::string> pending_key;
  mutable std::string text;
  mutable bool text_valid = true;

  // Places v where the document stands and returns where it went.
  Json* add(Json v) {
    text_valid = false;
    if (open.empty()) {
      root = std::move(v);
      has_root = true;
      return &root;
    }
    Json& parent = *open.back();
    if (parent.is_object()) {
      if (!pending_key) throw std::logic_error("JsonWriter: a value in an object needs a key");
      Json& slot = parent[*pending_key];
      pending_key.reset();
      slot = std::move(v);
      return &slot;
    }
    parent.push_back(std::move(v));
    return &parent.back();
  }
  void close(bool object) {
    if (open.empty() || open.back()->is_object() != object) {
      throw std::logic_error(object ? "JsonWriter: end_object without begin_object"
                                    : "JsonWriter: end_array without begin_array");
    }
    open.pop_back();
    text_valid = false;
  }
};

JsonWriter::JsonWriter() : impl_(std::make_unique<Impl>()) {}
JsonWriter::~JsonWriter() = default;
JsonWriter::JsonWriter(JsonWriter&&) noexcept = default;
JsonWriter& JsonWriter::operator=(JsonWriter&&) noexcept = default;

JsonWriter& JsonWriter::begin_object() {
  impl_->open.push_back(impl_->add(Json::object()));
  return *this;
}
JsonWriter& JsonWriter::end_object() {
  impl_->close(true);
  return *this;
}
JsonWriter& JsonWriter::begin_array() {
  impl_->open.push_back(impl_->add(Json::array()));
  return *this;
}
JsonWriter& JsonWriter::end_array() {
  impl_->close(false);
  return *this;
}

JsonWriter& JsonWriter::key(std::string_view k) {
  impl_->pending_key = std::string(k);
  return *this;
}
JsonWriter& JsonWriter::value(std::string_view s) {
  impl_->add(Json(std::string(s)));
  return *this;
}
JsonWriter& JsonWriter::value(bool b) {
  impl_->add(Json(b));
  return *this;
}
JsonWriter& JsonWriter::value(double d) {
  impl_->add(std::isfinite(d) ? Json(d) : Json(nullptr));
  return *this;
}
JsonWriter& JsonWriter::value(long long i) {
  impl_->add(Json(static_cast<std::int64_t>(i)));
  return *this;
}
JsonWriter& JsonWriter::value(unsigned long long i) {
  impl_->add(Json(static_cast<std::uint64_t>(i)));
  return *this;
}
JsonWriter& JsonWriter::null() {
  impl_->add(Json(nullptr));
  return *this;
}
JsonWriter& JsonWriter::raw(std::string_view json) {
  try {
    impl_->add(Json::parse(json));
  } catch (const Json::exception& e) {
    throw std::invalid_argument(std::string("JsonWriter::raw: not JSON: ") + e.what());
  }
  return *this;
}

const std::string& JsonWriter::str() const {
  if (!impl_->text_valid) {
    // Invalid UTF-8 becomes U+FFFD rather than an exception or invalid output.
    impl_->text = impl_->has_root ? impl_->root.dump(-1, ' ', false, Json::error_handler_t::replace)
                                  : std::string();
    impl_->text_valid = true;
  }
  return impl_->text;
}

}  // namespace tweezers::common
