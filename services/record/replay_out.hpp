#pragma once
// Replay's writers: one per replayed topic, publishing a recorded CDR payload as a sample
// of its type (a frame deserialised straight into a writer loan, the rest into a sample
// kept for the purpose), with the recorded stamps unchanged.
#include <memory>

#include "runtime/node.hpp"
#include "services/record/catalog.hpp"
#include "services/record/cdr.hpp"

namespace tweezers::record {

class OutBase {
 public:
  virtual ~OutBase() = default;
  // False when the payload does not decode as the topic's type or the write failed.
  virtual bool publish(const std::uint8_t* data, std::size_t size) = 0;
  virtual int matched() const = 0;
  std::uint64_t published = 0;
  std::uint64_t failed = 0;
};

template <class PST>
class Out final : public OutBase {
 public:
  using Sample = typename PST::type;
  Out(runtime::Node& node, const TopicInfo& t)
      : writer_(node.make_writer<PST>(t.topic, t.role)),
        loaned_(t.kind == TopicKind::kFrame),
        sample_(loaned_ ? nullptr : std::make_unique<Sample>()) {}
  bool publish(const std::uint8_t* data, std::size_t size) override {
    bool ok = false;
    if (loaned_) {
      Sample* s = writer_.loan();
      if (s != nullptr && from_cdr(type_, data, size, *s)) {
        ok = writer_.publish_loan(s);
      } else if (s != nullptr) {
        writer_.discard_loan(s);
      }
    } else {
      ok = from_cdr(type_, data, size, *sample_) && writer_.write(*sample_);
    }
    ++(ok ? published : failed);
    return ok;
  }
  int matched() const override { return writer_.matched(); }

 private:
  runtime::Writer<PST> writer_;
  PST type_;
  bool loaned_;
  std::unique_ptr<Sample> sample_;
};

inline std::unique_ptr<OutBase> make_out(runtime::Node& node, const TopicInfo& t) {
  return with_type(t.kind, [&](auto type) -> std::unique_ptr<OutBase> {
    return std::make_unique<Out<typename decltype(type)::type>>(node, t);
  });
}

}  // namespace tweezers::record
