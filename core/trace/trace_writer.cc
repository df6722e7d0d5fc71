#include "core/trace/trace_writer.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <stdexcept>

namespace inhand {

TraceWriter::TraceWriter(std::string final_path) : final_path_(std::move(final_path)) {
  if (final_path_.size() < 4 || final_path_.compare(final_path_.size() - 4, 4, ".csv") != 0)
    throw std::invalid_argument("trace path must end in .csv: " + final_path_);
  partial_path_ = final_path_.substr(0, final_path_.size() - 4) + ".partial.csv";
  fd_ = open(partial_path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd_ < 0)
    throw std::runtime_error(partial_path_ + ": cannot create the trace: " + std::strerror(errno));
  names_.push_back("time");
  row_.push_back(0.0);
}

TraceWriter::~TraceWriter() { Abandon(); }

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
  header_written_ = true;
  Write(h);
}

void TraceWriter::Write(const std::string& text) {
  // whole rows only reach the file: a killed run leaves at most its last line cut (and
  // without its newline), and a failed write (a full disk) is taken back to the last whole row
  for (size_t done = 0; done < text.size();) {
    const ssize_t n = ::write(fd_, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int err = n < 0 ? errno : ENOSPC;
      if (ftruncate(fd_, static_cast<off_t>(bytes_)) == 0) lseek(fd_, 0, SEEK_END);
      throw std::runtime_error(partial_path_ + ": cannot write: " + std::strerror(err));
    }
    done += static_cast<size_t>(n);
  }
  bytes_ += text.size();
}

void TraceWriter::EndRow() {
  if (fd_ < 0) throw std::logic_error("trace already closed");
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
    std::string out;
    out.swap(buffer_);
    Write(out);
  }
}

void TraceWriter::Close() {
  if (fd_ < 0) return;
  const int fd = fd_;
  try {
    if (!header_written_) WriteHeader();
    std::string out;
    out.swap(buffer_);
    Write(out);
  } catch (...) {
    ::close(fd);
    fd_ = -1;
    throw;
  }
  fd_ = -1;
  if (::close(fd) != 0)
    throw std::runtime_error(partial_path_ + ": cannot close: " + std::strerror(errno));
}

std::string TraceWriter::Finalize() {
  Close();
  if (std::rename(partial_path_.c_str(), final_path_.c_str()) != 0)
    throw std::runtime_error(partial_path_ + ": cannot rename to " + final_path_ + ": " +
                             std::strerror(errno));
  finalized_ = true;
  return final_path_;
}

std::string TraceWriter::ClosePartial() {
  Close();
  return partial_path_;
}

std::string TraceWriter::Abandon() noexcept {
  try {
    Close();
  } catch (...) {
    // the run has already failed; what reached the file stays
  }
  return finalized_ ? final_path_ : partial_path_;
}

}  // namespace inhand
