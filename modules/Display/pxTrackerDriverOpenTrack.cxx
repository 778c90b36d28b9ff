// SPDX-License-Identifier: GPL-3.0-or-later
#include "pxTrackerDriverOpenTrack.h"

#include "pxError.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <sstream>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

namespace parallax
{
namespace
{
const char* const AxisNames[6] = { "x", "y", "z", "yaw", "pitch", "roll" };

/** A little-endian IEEE double from 8 bytes, on any host. */
double littleEndianDouble(const unsigned char* p)
{
  std::uint64_t bits = 0;
  for (int i = 7; i >= 0; --i)
  {
    bits = (bits << 8) | p[i];
  }
  double v = 0.0;
  std::memcpy(&v, &bits, sizeof v);
  return v;
}
} // namespace

TrackerDriverOpenTrack::~TrackerDriverOpenTrack()
{
  this->close();
}

HeadPose TrackerDriverOpenTrack::poseFromValues(const std::array<double, 6>& values,
  const Vec3& origin,
  const std::array<bool, 6>& invert)
{
  std::array<double, 6> v = values;
  for (int k = 0; k < 6; ++k)
  {
    if (invert[k])
    {
      v[k] = -v[k];
    }
  }
  HeadPose pose;
  for (int k = 0; k < 3; ++k)
  {
    pose.Position[k] = origin[k] + v[k] / 100.0; // centimetres -> metres
  }
  pose.Yaw = v[3];
  pose.Pitch = v[4];
  pose.Roll = v[5];
  return pose;
}

void TrackerDriverOpenTrack::open(const TrackerSpec& spec)
{
  this->close();
  const std::string where = "tracker '" + spec.Text + "'";
  std::string host = "0.0.0.0";
  std::string portText = spec.Argument.empty() ? "4242" : spec.Argument;
  const std::size_t colon = spec.Argument.rfind(':');
  if (colon != std::string::npos)
  {
    host = spec.Argument.substr(0, colon);
    portText = spec.Argument.substr(colon + 1);
  }
  char* end = nullptr;
  const long port = std::strtol(portText.c_str(), &end, 10);
  if (portText.empty() || *end != '\0' || port < 0 || port > 65535)
  {
    throw Error(where, "the port must be a number in 0..65535 (is '" + portText + "')");
  }
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_port = htons(static_cast<std::uint16_t>(port));
  if (::inet_pton(AF_INET, host.c_str(), &address.sin_addr) != 1)
  {
    throw Error(where, "'" + host + "' is not an IPv4 address");
  }
  Vec3 origin{ 0.0, 0.0, 0.6 };
  if (spec.Options.count("origin"))
  {
    std::stringstream in(spec.option("origin"));
    std::string item;
    int k = 0;
    while (std::getline(in, item, ','))
    {
      char* e = nullptr;
      const double v = std::strtod(item.c_str(), &e);
      if (k >= 3 || item.empty() || *e != '\0' || !std::isfinite(v))
      {
        k = -1;
        break;
      }
      origin[k++] = v;
    }
    if (k != 3)
    {
      throw Error(where, "origin must be x,y,z in metres (is '" + spec.option("origin") + "')");
    }
  }
  std::array<bool, 6> invert{ { false, false, false, false, false, false } };
  if (spec.Options.count("invert"))
  {
    std::stringstream in(spec.option("invert"));
    std::string item;
    while (std::getline(in, item, ','))
    {
      bool known = false;
      for (int k = 0; k < 6; ++k)
      {
        if (item == AxisNames[k])
        {
          invert[k] = known = true;
        }
      }
      if (!known)
      {
        throw Error(where, "invert: unknown axis '" + item + "' (x, y, z, yaw, pitch, roll)");
      }
    }
  }
  for (const auto& [key, value] : spec.Options)
  {
    if (key != "origin" && key != "invert")
    {
      throw Error(where, "unknown option '" + key + "' (origin, invert)");
    }
  }
  const int fd = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  if (fd < 0)
  {
    throw Error(where, std::string("cannot create a UDP socket: ") + std::strerror(errno));
  }
  if (::bind(fd, reinterpret_cast<const sockaddr*>(&address), sizeof address) != 0)
  {
    const int code = errno;
    ::close(fd);
    throw Error(where,
      "cannot listen on " + host + ":" + portText + ": " + std::strerror(code) +
        (code == EADDRINUSE ? " (another program, perhaps OpenTrack's input, uses the port)" : ""));
  }
  sockaddr_in bound{};
  socklen_t length = sizeof bound;
  ::getsockname(fd, reinterpret_cast<sockaddr*>(&bound), &length);
  this->Socket = fd;
  this->Port = ntohs(bound.sin_port);
  this->Origin = origin;
  this->Invert = invert;
  this->Rejected = 0;
  this->Problem.clear();
  this->Start = std::chrono::steady_clock::now();
}

std::optional<TrackerSample> TrackerDriverOpenTrack::poll(double timeoutSeconds)
{
  if (this->Socket < 0)
  {
    return std::nullopt;
  }
  const auto deadline = std::chrono::steady_clock::now() +
                        std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                          std::chrono::duration<double>(std::max(0.0, timeoutSeconds)));
  for (;;)
  {
    const double left =
      std::chrono::duration<double>(deadline - std::chrono::steady_clock::now()).count();
    pollfd p{ this->Socket, POLLIN, 0 };
    const int ready = ::poll(&p, 1, left > 0 ? static_cast<int>(std::ceil(left * 1000.0)) : 0);
    if (ready < 0 && errno == EINTR)
    {
      continue;
    }
    if (ready <= 0)
    {
      return std::nullopt;
    }
    unsigned char buffer[512];
    const ssize_t n = ::recv(this->Socket, buffer, sizeof buffer, 0);
    const double now =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - this->Start).count();
    if (n < 0)
    {
      if (errno == EINTR || errno == EAGAIN)
      {
        continue;
      }
      this->Problem = std::string("receive failed: ") + std::strerror(errno);
      return std::nullopt;
    }
    if (n != 48)
    {
      ++this->Rejected;
      this->Problem = "dropped a datagram of " + std::to_string(n) +
                      " bytes (OpenTrack sends 48: six doubles x, y, z, yaw, pitch, roll)";
      continue;
    }
    std::array<double, 6> values{};
    bool finite = true;
    for (int k = 0; k < 6; ++k)
    {
      values[k] = littleEndianDouble(buffer + 8 * k);
      finite = finite && std::isfinite(values[k]);
    }
    if (!finite)
    {
      ++this->Rejected;
      this->Problem = "dropped a datagram with a value that is not a finite number";
      continue;
    }
    return TrackerSample{ poseFromValues(values, this->Origin, this->Invert), now };
  }
}

void TrackerDriverOpenTrack::close()
{
  if (this->Socket >= 0)
  {
    ::close(this->Socket);
    this->Socket = -1;
  }
}
} // namespace parallax
