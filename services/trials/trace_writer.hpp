#pragma once
// --trace: one CSV row per frame of a trial, the sim's ground truth beside what the
// tracker saw (vision/features), what the servo did (servo/status) and where the frame's
// time went (the trace of the command that answered it, hand/joint_state's
// last_applied). The messages are gathered as they come, by frame_seq, and written once
// the trial has ended; a frame the tracker or the servo did not answer has empty cells.
#include <cstdint>
#include <map>
#include <ostream>
#include <string>
#include <vector>

#include "msgs/tweezersPubSubTypes.h"

namespace tweezers::trials {

class TraceWriter {
 public:
  void add_truth(const msgs::GroundTruth& g) { truth_.push_back(g); }
  void add_features(const msgs::Features& f) { features_[f.trace().frame_seq()] = f; }
  void add_status(const msgs::ServoStatus& s) { status_[s.trace().frame_seq()] = s; }
  void add_applied(const msgs::Trace& a) { applied_[a.frame_seq()] = a; }

  // The header and a row per ground-truth frame, in the order they came.
  void write(std::ostream& out) const;
  // Writes the CSV to path; false when it could not be written.
  bool write_file(const std::string& path) const;
  // Forgets the trial (after writing it).
  void clear();
  std::size_t rows() const { return truth_.size(); }

 private:
  void write_row(std::ostream& f, const msgs::GroundTruth& g) const;
  std::vector<msgs::GroundTruth> truth_;
  std::map<std::uint64_t, msgs::Features> features_;
  std::map<std::uint64_t, msgs::ServoStatus> status_;
  std::map<std::uint64_t, msgs::Trace> applied_;
};

}  // namespace tweezers::trials
