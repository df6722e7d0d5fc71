#include "core/trace/trace_writer.h"

#include <charconv>
#include <cmath>
#include <filesystem>
#include <stdexcept>

namespace inhand {

TraceWriter::TraceWriter(std::string final_path) : final_path_(std::move(final_path)) {
  if (final_path_.size() < 4 || final_path_.compare(final_path_.size() - 4, 4, ".csv") != 0)
    throw std::invalid_argument("trace path must end in .csv: " + final_path_);
  partial_path_ = final_path_.substr(0, final_path_.size() - 4) + ".partial.csv";
  file_ = std::fopen(partial_path_.c_str(), "w");
  if (!file_) throw std::runtime_error("cannot create trace " + partial_path_);
  names_.push_back("time");
  row_.push_back(0.0);
}

TraceWriter::~TraceWriter() { Close(); }

int TraceWriter::Add(const std::string& name) {
  if (header_written_) throw std::logic_error("trace column added after the first row: " + name);
  for (const auto& n : names_)
    if (n == name) throw std::logic_error("duplicate trace column: " + name);
  names_.push_back(name);
  row_.push_back(0.0);
  return static_cast<int>(names_.size()) - 1;
}

int TraceWriter::AddVec3(const std::string& name) {
  const int first = Add(name + "/x");
  Add(name + "/y");
  Add(name + "/z");
  return first;
}

int TraceWriter::AddQuat(const std::string& name) {
  const int first = Add(name + "/w");
  Add(name + "/x");
  Add(name + "/y");
  Add(name + "/z");
  return first;
}

void TraceWriter::SetVec3(int first, const Vec3& v) {
  for (int k = 0; k < 3; ++k) row_[first + k] = v[k];
}

void TraceWriter::SetQuat(int first, const Quat& q) {
  row_[first] = q.w();
  row_[first + 1] = q.x();
  row_[first + 2] = q.y();
  row_[first + 3] = q.z();
}

void TraceWriter::WriteHeader() {
  std::string h;
  for (size_t i = 0; i < names_.size(); ++i) h += (i ? "," : "") + names_[i];
  h += '\n';
  std::fwrite(h.data(), 1, h.size(), file_);
  header_written_ = true;
}

void TraceWriter::EndRow() {
  if (!file_) throw std::logic_error("trace already closed");
  if (!header_written_) WriteHeader();
  char buf[32];
  for (size_t i = 0; i < row_.size(); ++i) {
    if (i) buffer_ += ',';
    const double v = row_[i];
    if (!std::isfinite(v)) {
      buffer_ += "nan";
      continue;
    }
    // shortest representation that reads back to the same double
    auto [end, ec] = std::to_chars(buf, buf + sizeof(buf), v);
    buffer_.append(buf, end);
  }
  buffer_ += '\n';
  ++rows_;
  if (buffer_.size() > (1 << 16)) {
    std::fwrite(buffer_.data(), 1, buffer_.size(), file_);
    buffer_.clear();
  }
}

void TraceWriter::Close() {
  if (!file_) return;
  if (!header_written_) WriteHeader();
  std::fwrite(buffer_.data(), 1, buffer_.size(), file_);
  buffer_.clear();
  std::fclose(file_);
  file_ = nullptr;
}

std::string TraceWriter::Finalize() {
  Close();
  std::filesystem::rename(partial_path_, final_path_);
  return final_path_;
}

std::string TraceWriter::Abandon() {
  Close();
  return partial_path_;
}

}  // namespace inhand
