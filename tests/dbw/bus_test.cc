// The three buses behind dbw::Bus, the UDP datagram layout and the pose stream.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <system_error>

#include "common/input_error.h"
#include "dbw/clock.h"
#include "dbw/in_process_bus.h"
#include "dbw/messages.h"
#include "dbw/pose_stream.h"
#include "dbw/socketcan_bus.h"
#include "dbw/udp_bus.h"

namespace autopath::dbw {
namespace {

TEST(DbwUdpLayout, DocumentedBytes) {
  const CanFrame f = EncodeSteeringCmd({.enable = true, .position_rad = -1.5, .rotation_rate_radps = 3.3});
  const auto d = EncodeUdpCan(f);
  const std::array<std::uint8_t, 16> expected = {0x00, 0x00, 0x01, 0x2C, 0x05, 0, 0, 0,
                                                 0x01, 0xFA, 0x24, 0x0C, 0xE4, 0, 0, 0};
  EXPECT_EQ(d, expected);
  const auto back = DecodeUdpCan(d.data(), d.size());
  ASSERT_TRUE(back.has_value());
  EXPECT_EQ(*back, f);
}

TEST(DbwUdpLayout, RefusesMalformed) {
  auto d = EncodeUdpCan(EncodeAccelCmd({.pedal = 0.5}));
  EXPECT_FALSE(DecodeUdpCan(d.data(), 15).has_value());   // size
  auto dlc = d;
  dlc[4] = 9;
  EXPECT_FALSE(DecodeUdpCan(dlc.data(), dlc.size()).has_value());
  auto ext = d;
  ext[0] = 0x80;   // extended-frame flag
  EXPECT_FALSE(DecodeUdpCan(ext.data(), ext.size()).has_value());
  auto big = d;
  big[2] = 0x08;   // id 0x800
  EXPECT_FALSE(DecodeUdpCan(big.data(), big.size()).has_value());
}

TEST(DbwUdpBus, LoopbackBothWaysAndTimeout) {
  auto car = UdpBus::Listen({"127.0.0.1", 0});
  auto pc = UdpBus::Connect({"127.0.0.1", car->local_port()});
  CanFrame got;
  // The car knows no peer before the first frame: its send fails with a reason, it does not block.
  EXPECT_FALSE(car->Send(EncodeGlobalRpt2({})));
  EXPECT_NE(car->last_error().find("no peer"), std::string::npos);
  // Silent bus: Receive returns kTimeout after its timeout instead of blocking.
  EXPECT_EQ(pc->Receive(&got, 0.01), ReceiveResult::kTimeout);
  EXPECT_EQ(pc->Receive(&got, 0.0), ReceiveResult::kTimeout);
  const CanFrame cmd = EncodeBrakeCmd({.enable = true, .pedal = 0.4});
  ASSERT_TRUE(pc->Send(cmd));
  ASSERT_EQ(car->Receive(&got, 1.0), ReceiveResult::kFrame);
  EXPECT_EQ(got, cmd);
  const CanFrame rpt = EncodeVehicleSpeedRpt({SignalValue::Of(3.2)});
  ASSERT_TRUE(car->Send(rpt));
  ASSERT_EQ(pc->Receive(&got, 1.0), ReceiveResult::kFrame);
  EXPECT_EQ(got, rpt);
}

TEST(DbwUdpBus, MalformedDatagramsAreSkippedAndCounted) {
  auto car = UdpBus::Listen({"127.0.0.1", 0});
  const UdpEndpoint car_address{"127.0.0.1", car->local_port()};
  UdpSocket sender({"127.0.0.1", 0}, &car_address);
  const std::uint8_t junk[5] = {1, 2, 3, 4, 5};
  ASSERT_TRUE(sender.Send(junk, sizeof(junk)));
  const auto good = EncodeUdpCan(EncodeAccelCmd({.pedal = 0.1}));
  ASSERT_TRUE(sender.Send(good.data(), good.size()));
  CanFrame got;
  ASSERT_EQ(car->Receive(&got, 1.0), ReceiveResult::kFrame);
  EXPECT_EQ(got.id, id::kAccelCmd);
  EXPECT_EQ(car->malformed(), 1);
}

TEST(DbwUdpBus, UrlParsing) {
  const UdpEndpoint e = ParseUdpUrl("udp://127.0.0.1:5000", "--bus");
  EXPECT_EQ(e.host, "127.0.0.1");
  EXPECT_EQ(e.port, 5000);
  EXPECT_EQ(ParseUdpUrl("udp://:7", "--pose").host, "");
  EXPECT_THROW(ParseUdpUrl("tcp://1.2.3.4:5", "--bus"), InputError);
  EXPECT_THROW(ParseUdpUrl("udp://1.2.3.4", "--bus"), InputError);
  EXPECT_THROW(ParseUdpUrl("udp://1.2.3.4:70000", "--bus"), InputError);
  EXPECT_THROW(ParseUdpUrl("udp://localhost:5", "--bus"), InputError);
  try {
    ParseUdpUrl("udp://1.2.3.4:x", "--bus");
  } catch (const InputError& err) {
    EXPECT_EQ(err.key(), "--bus");
  }
}

TEST(DbwSocketCan, OpensOrSkipsWithReason) {
  try {
    SocketCanBus bus("can0");
    // A kernel with CAN and a can0: the bus answers without blocking.
    CanFrame f;
    EXPECT_NE(bus.Receive(&f, 0.0), ReceiveResult::kError) << bus.last_error();
  } catch (const std::system_error& e) {
    if (e.code().value() == EAFNOSUPPORT) {
      GTEST_SKIP() << "no SocketCAN in this kernel: socket(PF_CAN) failed with EAFNOSUPPORT (" << e.what() << ")";
    }
    if (e.code().value() == ENODEV) GTEST_SKIP() << "SocketCAN works but there is no can0: " << e.what();
    FAIL() << "unexpected SocketCAN failure: " << e.what();
  }
}

TEST(DbwInProcessBus, DeliversTapsAndWaitsThroughTheClock) {
  ManualClock clock;
  InProcessLink link(clock);
  const CanFrame a = EncodeAccelCmd({.pedal = 0.3});
  ASSERT_TRUE(link.end(0).Send(a));
  EXPECT_TRUE(link.pending(1));
  CanFrame got;
  ASSERT_EQ(link.end(1).Receive(&got, 0.0), ReceiveResult::kFrame);
  EXPECT_EQ(got, a);
  // Nothing more: a wait of 0.1 s moves simulated time by exactly 0.1 s and times out.
  EXPECT_EQ(link.end(1).Receive(&got, 0.1), ReceiveResult::kTimeout);
  EXPECT_DOUBLE_EQ(clock.Now(), 0.1);
  ASSERT_EQ(link.tap().size(), 1u);
  EXPECT_EQ(link.tap()[0].from_end, 0);
  EXPECT_DOUBLE_EQ(link.tap()[0].time_s, 0.0);
}

// A participant that sends one frame at t = 0.25 s.
class OneShot : public ManualClock::Participant {
 public:
  explicit OneShot(Bus& bus) : bus_(bus) {}
  double NextEventTime() const override { return sent_ ? 1e300 : 0.25; }
  void RunEvents(double) override {
    bus_.Send(EncodeEstopRpt({}));
    sent_ = true;
  }

 private:
  Bus& bus_;
  bool sent_ = false;
};

TEST(DbwInProcessBus, ReceiveWakesWhenThePeerSends) {
  ManualClock clock;
  InProcessLink link(clock);
  OneShot peer(link.end(1));
  clock.AddParticipant(&peer);
  CanFrame got;
  ASSERT_EQ(link.end(0).Receive(&got, 1.0), ReceiveResult::kFrame);
  EXPECT_DOUBLE_EQ(clock.Now(), 0.25);
  EXPECT_EQ(got.id, id::kEstopRpt);
}

TEST(DbwPoseStream, LayoutAndUdpRoundTrip) {
  PoseSample s;
  s.sequence = 0x01020304;
  s.sender_time_s = 1.5;
  s.pose = {10.0, -2.0, 0.5};
  s.speed_mps = 4.0;
  s.yaw_rate_radps = 0.1;
  const auto d = EncodePose(s);
  EXPECT_EQ(std::memcmp(d.data(), "APOS", 4), 0);
  EXPECT_EQ(d[4], 1);
  EXPECT_EQ(d[8], 0x01);
  EXPECT_EQ(d[11], 0x04);
  // 1.5 = 0x3FF8000000000000, big-endian at byte 16.
  EXPECT_EQ(d[16], 0x3F);
  EXPECT_EQ(d[17], 0xF8);
  EXPECT_EQ(d[18], 0x00);
  auto bad = d;
  bad[4] = 2;
  EXPECT_FALSE(DecodePose(bad.data(), bad.size()).has_value());
  EXPECT_FALSE(DecodePose(d.data(), 80).has_value());

  auto rx = UdpPoseChannel::Receiver({"127.0.0.1", 0});
  auto tx = UdpPoseChannel::Sender({"127.0.0.1", rx->local_port()});
  EXPECT_FALSE(rx->Poll().has_value());
  ASSERT_TRUE(tx->Send(s));
  std::optional<PoseSample> got;
  for (int i = 0; i < 1000 && !got; ++i) {
    got = rx->Poll();
    if (!got) ::usleep(1000);
  }
  ASSERT_TRUE(got.has_value());
  EXPECT_EQ(got->sequence, s.sequence);
  EXPECT_DOUBLE_EQ(got->pose.x_m, 10.0);
  EXPECT_DOUBLE_EQ(got->pose.yaw_rad, 0.5);
  EXPECT_DOUBLE_EQ(got->yaw_rate_radps, 0.1);
}

}  // namespace
}  // namespace autopath::dbw
