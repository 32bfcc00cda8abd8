#include "report/trace_writer.h"

#include <cerrno>
#include <charconv>
#include <cstring>

#include "dem/world.h"
#include "common/input_error.h"

namespace repose {

namespace {

void Append(std::string& line, double value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);  // shortest round-trip form
  line.append(buffer, result.ptr);
}

}  // namespace

TraceWriter::TraceWriter(const std::filesystem::path& path)
    : mFile(std::fopen(path.c_str(), "w")), mPath(path.string()), mLastFlush(std::chrono::steady_clock::now()) {
  if (mFile == nullptr) throw InputError(mPath + ": cannot write the trace (" + std::strerror(errno) + ")");
  std::fputs("t,body,x,y,z,vx,vy,vz,wx,wy,wz,qw,qx,qy,qz\n", mFile);
}

TraceWriter::TraceWriter(const std::filesystem::path& path, std::uint64_t bytes)
    : mFile(nullptr), mPath(path.string()), mLastFlush(std::chrono::steady_clock::now()) {
  std::error_code error;
  const std::uintmax_t size = std::filesystem::file_size(path, error);
  if (error || size < bytes) {
    throw InputError(mPath + ": the trace to resume holds " + (error ? std::string("nothing") : std::to_string(size) + " bytes") +
                     ", less than the " + std::to_string(bytes) + " of the checkpoint");
  }
  std::filesystem::resize_file(path, bytes, error);
  if (!error) mFile = std::fopen(path.c_str(), "a");
  if (mFile == nullptr) throw InputError(mPath + ": cannot resume the trace (" + std::strerror(errno) + ")");
}

TraceWriter::~TraceWriter() { std::fclose(mFile); }

std::uint64_t TraceWriter::FlushedBytes() {
  if (std::fflush(mFile) != 0) throw InputError(mPath + ": cannot write the trace (" + std::strerror(errno) + ")");
  mLastFlush = std::chrono::steady_clock::now();
  const long at = std::ftell(mFile);
  if (at < 0) throw InputError(mPath + ": cannot tell the trace's length");
  return static_cast<std::uint64_t>(at);
}

void TraceWriter::Write(const dem::World& world) {
  const double t = world.Time();
  for (std::int64_t id = 0; id < world.BodyCount(); ++id) {
    const dem::BodyState body = world.Body(id);
    mLine.clear();
    Append(mLine, t);
    mLine += ',';
    mLine += std::to_string(id);
    const double values[] = {body.position.x,        body.position.y,        body.position.z,
                             body.velocity.x,        body.velocity.y,        body.velocity.z,
                             body.angularVelocity.x, body.angularVelocity.y, body.angularVelocity.z,
                             body.orientation.w,     body.orientation.x,     body.orientation.y,
                             body.orientation.z};
    for (const double value : values) {
      mLine += ',';
      Append(mLine, value);
    }
    mLine += '\n';
    std::fwrite(mLine.data(), 1, mLine.size(), mFile);
  }
  const auto now = std::chrono::steady_clock::now();
  if (now - mLastFlush >= std::chrono::duration<double>(cFlushSeconds)) {
    std::fflush(mFile);
    mLastFlush = now;
  }
}

}  // namespace repose
