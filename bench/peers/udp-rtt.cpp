// bench/peers/udp-rtt: a native DS stand-in for the latency rows of bench/rio-sim (issue 25).
// Sends one control packet (hex) to 127.0.0.1:PORT every INTERVAL ms, COUNT times, from a
// socket bound to 127.0.0.1:LISTEN (where the robot replies), and times each reply by its
// sequence. Native so the figure is the robot's and the kernel's: a Node client's own timers and
// garbage collector added a millisecond to the p99 here. Prints one JSON line: the latencies, ms.
#include <arpa/inet.h>
#include <poll.h>
#include <sys/socket.h>
#include <time.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

static double nowMs() {
  timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return t.tv_sec * 1e3 + t.tv_nsec / 1e6;
}

int main(int argc, char** argv) {
  if (argc < 6) {
    std::fprintf(stderr, "usage: udp-rtt PORT LISTEN COUNT INTERVAL_MS PACKET_HEX\n");
    return 2;
  }
  const int port = std::atoi(argv[1]), listen = std::atoi(argv[2]), count = std::atoi(argv[3]);
  const double interval = std::atof(argv[4]);
  std::vector<unsigned char> packet;
  for (const char* h = argv[5]; h[0] && h[1]; h += 2) packet.push_back(std::stoi(std::string(h, 2), nullptr, 16));
  if (packet.size() < 6 || count <= 0 || count > 65536) return 2;
  const int s = socket(AF_INET, SOCK_DGRAM, 0);
  sockaddr_in me{};
  me.sin_family = AF_INET;
  me.sin_addr.s_addr = htonl(INADDR_LOOPBACK);  // loopback only
  me.sin_port = htons(listen);
  if (bind(s, reinterpret_cast<sockaddr*>(&me), sizeof me) != 0) {
    std::perror("udp-rtt: bind");
    return 1;
  }
  sockaddr_in to = me;
  to.sin_port = htons(port);
  std::vector<double> sentAt(65536, -1);
  std::vector<double> latencies;
  const double start = nowMs();
  // Each packet at its deadline; replies read as they come, until 300 ms after the last send.
  for (int sent = 0; sent <= count;) {
    const double due = sent < count ? start + sent * interval : start + count * interval + 300;
    const double wait = due - nowMs();
    pollfd p{s, POLLIN, 0};
    if (wait > 0 && poll(&p, 1, static_cast<int>(wait) + 1) > 0) {
      unsigned char reply[1500];
      const ssize_t n = recv(s, reply, sizeof reply, 0);
      if (n >= 2) {
        const int seq = (reply[0] << 8) | reply[1];
        if (sentAt[seq] >= 0) latencies.push_back(nowMs() - sentAt[seq]), sentAt[seq] = -1;
      }
      continue;
    }
    if (nowMs() < due) continue;
    if (sent == count) break;
    const int seq = sent & 0xffff;
    packet[0] = seq >> 8;
    packet[1] = seq & 0xff;
    sentAt[seq] = nowMs();
    sendto(s, packet.data(), packet.size(), 0, reinterpret_cast<sockaddr*>(&to), sizeof to);
    sent++;
  }
  std::printf("{\"latencies\":[");
  for (size_t i = 0; i < latencies.size(); i++) std::printf(i ? ",%.4f" : "%.4f", latencies[i]);
  std::printf("]}\n");
  close(s);
  return 0;
}
