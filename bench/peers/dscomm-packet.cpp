// bench/peers/dscomm-packet: WPILib's own DS packet code, halsim::DSCommPacket from the
// robotpy-halsim-ds-socket wheel (the simulated robot the e2e tests talk to), as the peer of
// issue 25: DecodeUDP over a DS -> roboRIO control packet, SetupSendBuffer for the reply. The
// wheel ships the library, not the class's header: the class is declared here by the member
// functions the library exports, over storage larger than the real object, and only those are
// called. Prints one JSON line: per-call ns for each, the best of ROUNDS rounds of CALLS calls,
// and the reply's bytes (hex), which bench/codec.ts checks against its own encoder's before it
// prints a figure.
#include <chrono>
#include <cstdio>
#include <cstring>
#include <span>
#include <string>
#include <vector>

#include <wpi/SmallVector.h>
#include <wpinet/raw_uv_ostream.h>
#include <wpinet/uv/Buffer.h>

namespace halsim {
class DSCommPacket {
 public:
  DSCommPacket();
  void DecodeUDP(std::span<const uint8_t> packet);
  void SetupSendBuffer(wpi::raw_uv_ostream& buf);

 private:
  alignas(64) unsigned char storage[1 << 16];
};
}  // namespace halsim

// The simulated HAL the reply reads its state from (joystick outputs, battery): initialized once.
extern "C" int32_t HAL_Initialize(int32_t timeout, int32_t mode);

static std::vector<uint8_t> fromHex(const char* hex) {
  std::vector<uint8_t> out;
  for (size_t i = 0; hex[i] && hex[i + 1]; i += 2) out.push_back(std::stoi(std::string(hex + i, 2), nullptr, 16));
  return out;
}

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: dscomm-packet CONTROL_PACKET_HEX CALLS [ROUNDS]\n");
    return 2;
  }
  auto packet = fromHex(argv[1]);
  long calls = std::stol(argv[2]);
  int rounds = argc > 3 ? std::stoi(argv[3]) : 5;
  HAL_Initialize(500, 0);
  auto* ds = new halsim::DSCommPacket();
  double decodeNs = 1e300, encodeNs = 1e300;
  std::string reply;
  wpi::SmallVector<wpi::uv::Buffer, 4> bufs;
  // The reply's buffer is one reused block (as frc-sim reuses its own): no allocation timed.
  static char block[4096];
  wpi::raw_uv_ostream out{bufs, [] { return wpi::uv::Buffer{block, sizeof block}; }};
  for (int round = 0; round < rounds; round++) {
    auto t0 = std::chrono::steady_clock::now();
    for (long i = 0; i < calls; i++) {
      packet[1] = static_cast<uint8_t>(i);  // a new sequence each call, as on the wire
      ds->DecodeUDP(packet);
    }
    auto t1 = std::chrono::steady_clock::now();
    decodeNs = std::min(decodeNs, std::chrono::duration<double, std::nano>(t1 - t0).count() / calls);
    t0 = std::chrono::steady_clock::now();
    for (long i = 0; i < calls; i++) {
      bufs.clear();
      out.reset();
      ds->SetupSendBuffer(out);
    }
    t1 = std::chrono::steady_clock::now();
    encodeNs = std::min(encodeNs, std::chrono::duration<double, std::nano>(t1 - t0).count() / calls);
    reply.clear();
    for (auto& b : bufs) {
      for (size_t k = 0; k < b.len; k++) {
        char h[3];
        std::snprintf(h, sizeof h, "%02x", static_cast<uint8_t>(b.base[k]));
        reply += h;
      }
    }
  }
  std::printf("{\"decodeNs\":%.2f,\"encodeNs\":%.2f,\"reply\":\"%s\"}\n", decodeNs, encodeNs, reply.c_str());
  return 0;
}
