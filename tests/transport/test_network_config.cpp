// The --network spec (network_config.hpp): parsing, the XML each vendor gets, and, over each vendor, two
// participants that find each other with the generated XML on loopback.
//   test_network_config [--gtest_filter=...] [--domain=N]   (the Exchange tests open DDS participants: ctest runs
//                                                             each one alone, through scripts/netns-run)
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstring>
#include <map>
#include <string>

#include "row/transport/backend_factory.hpp"
#include "row/transport/network_config.hpp"
#include "row/transport/transport.hpp"

namespace row::transport {
namespace {

int g_domain = 190;
using Kind = NetworkSettings::Kind;

NetworkSettings parsed(const std::string& spec) {
  auto r = parse_network(spec);
  if (auto* e = std::get_if<Error>(&r)) {
    ADD_FAILURE() << spec << ": " << e->message;
    return {};
  }
  return std::get<NetworkSettings>(r);
}

std::string xml_or_error(const std::variant<std::string, Error>& r) {
  if (const auto* e = std::get_if<Error>(&r)) return "ERROR: " + e->message;
  return std::get<std::string>(r);
}

// A host with two interfaces, as the test namespaces have them.
const InterfaceAddress table = [](const std::string& name) -> std::optional<std::string> {
  static const std::map<std::string, std::string> addresses{{"rowmh-a0", "10.232.0.1"}, {"lo", "127.0.0.1"}};
  const auto it = addresses.find(name);
  return it == addresses.end() ? std::nullopt : std::optional<std::string>(it->second);
};

TEST(ParseNetwork, ReadsEveryKind) {
  EXPECT_EQ(parsed("loopback").kind, Kind::loopback);

  const auto i = parsed("interface:rowmh-a0");
  EXPECT_EQ(i.kind, Kind::interface);
  EXPECT_EQ(i.interface, "rowmh-a0");

  const auto p = parsed("peers:10.232.0.1,10.232.0.2,10.232.0.3@eth1");
  EXPECT_EQ(p.kind, Kind::peers);
  EXPECT_EQ(p.interface, "eth1");
  EXPECT_EQ(p.peers, (std::vector<std::string>{"10.232.0.1", "10.232.0.2", "10.232.0.3"}));

  const auto d = parsed("discovery-server:10.232.0.1:11811@rowmh-a0");
  EXPECT_EQ(d.kind, Kind::discovery_server);
  EXPECT_EQ(d.server_address, "10.232.0.1");
  EXPECT_EQ(d.server_port, 11811);
  EXPECT_EQ(d.interface, "rowmh-a0");
}

TEST(ParseNetwork, WritesTheSpecItRead) {
  for (const char* spec : {"loopback", "interface:veth.7", "peers:192.168.1.20@wlan0", "peers:10.0.0.1,10.0.0.2@br-lan",
                           "discovery-server:127.0.0.1:1@lo", "discovery-server:10.232.0.1:65535@rowmh-a0"}) {
    EXPECT_EQ(to_string(parsed(spec)), spec);
  }
}

TEST(ParseNetwork, RefusesWhatItCannotUse) {
  struct Case {
    const char* spec;
    const char* says;
  };
  const Case cases[] = {
      {"", "is none of"},
      {"lan", "is none of"},
      {"interface:", "not an interface name"},
      {"interface:a-name-of-16-chars", "not an interface name"},
      {"interface:eth0;rm", "not an interface name"},
      {"interface:<x>", "not an interface name"},
      {"peers:10.0.0.1", "names no interface"},
      {"peers:@eth1", "not an IPv4 address"},
      {"peers:10.0.0.1,,10.0.0.2@eth1", "not an IPv4 address"},
      {"peers:10.0.0.256@eth1", "not an IPv4 address"},
      {"peers:host.example@eth1", "not an IPv4 address"},
      {"peers:10.0.0.1@", "not an interface name"},
      {"discovery-server:10.0.0.1@eth1", "names no port"},
      {"discovery-server:10.0.0.1:0@eth1", "not in 1..65535"},
      {"discovery-server:10.0.0.1:65536@eth1", "not in 1..65535"},
      {"discovery-server:10.0.0.1:-5@eth1", "not in 1..65535"},
      {"discovery-server:10.0.0.1:11811", "names no interface"},
      {"discovery-server:server:11811@eth1", "not an IPv4 address"},
  };
  for (const auto& c : cases) {
    const auto r = parse_network(c.spec);
    ASSERT_TRUE(std::holds_alternative<Error>(r)) << c.spec;
    const auto& e = std::get<Error>(r);
    EXPECT_EQ(e.status, Status::invalid_argument) << c.spec;
    EXPECT_NE(e.message.find(c.says), std::string::npos) << c.spec << ": " << e.message;
  }
}

TEST(CycloneNetworkXml, LoopbackKeepsTheShippedDefault) {
  EXPECT_EQ(xml_or_error(cyclonedds_network_xml(parsed("loopback"))), "");
}

TEST(CycloneNetworkXml, InterfaceUsesThatInterfaceWithMulticast) {
  const auto xml = xml_or_error(cyclonedds_network_xml(parsed("interface:rowmh-a0")));
  EXPECT_NE(xml.find("<NetworkInterface name=\"rowmh-a0\" multicast=\"true\"/>"), std::string::npos) << xml;
  EXPECT_NE(xml.find("<AllowMulticast>true</AllowMulticast>"), std::string::npos);
  EXPECT_NE(xml.find("<MulticastTimeToLive>1</MulticastTimeToLive>"), std::string::npos);
  EXPECT_NE(xml.find("<ParticipantIndex>none</ParticipantIndex>"), std::string::npos);
  EXPECT_EQ(xml.find("<Peer "), std::string::npos);
  EXPECT_EQ(xml.find("\"lo\""), std::string::npos);  // the one interface named, no other
  // Not the loopback file's timings: what made 100 vehicles across three hosts join (docs/deployment.md).
  EXPECT_NE(xml.find("<HeartbeatInterval min=\"50ms\" minsched=\"200ms\" max=\"2s\">500ms</HeartbeatInterval>"),
            std::string::npos);
  EXPECT_NE(xml.find("<SocketReceiveBufferSize min=\"4MB\"/>"), std::string::npos);
  EXPECT_NE(xml.find("<LeaseDuration>60s</LeaseDuration>"), std::string::npos);
  EXPECT_EQ(std::chrono::duration_cast<std::chrono::seconds>(network_participant_lease).count(), 60);
}

TEST(CycloneNetworkXml, PeersTurnMulticastOffAndListEveryPeer) {
  const auto xml = xml_or_error(cyclonedds_network_xml(parsed("peers:10.232.0.1,10.232.0.3@rowmh-b0")));
  EXPECT_NE(xml.find("<NetworkInterface name=\"rowmh-b0\"/>"), std::string::npos) << xml;
  EXPECT_NE(xml.find("<AllowMulticast>false</AllowMulticast>"), std::string::npos);
  EXPECT_NE(xml.find("<ParticipantIndex>auto</ParticipantIndex>"), std::string::npos);
  EXPECT_NE(xml.find("<MaxAutoParticipantIndex>" + std::to_string(peer_participants_per_host - 1) + "<"),
            std::string::npos);
  const auto first = xml.find("<Peer address=\"10.232.0.1\"/>");
  const auto second = xml.find("<Peer address=\"10.232.0.3\"/>");
  ASSERT_NE(first, std::string::npos);
  ASSERT_NE(second, std::string::npos);
  EXPECT_LT(first, second);
  EXPECT_EQ(xml.find("multicast=\"true\""), std::string::npos);
}

TEST(CycloneNetworkXml, RefusesADiscoveryServer) {
  const auto r = cyclonedds_network_xml(parsed("discovery-server:10.232.0.1:11811@rowmh-a0"));
  ASSERT_TRUE(std::holds_alternative<Error>(r));
  EXPECT_NE(std::get<Error>(r).message.find("peers:ADDR,ADDR,...@rowmh-a0"), std::string::npos)
      << std::get<Error>(r).message;
}

TEST(FastddsNetworkXml, InterfaceWhitelistsItsAddressAndDiscoversByMulticast) {
  const auto xml = xml_or_error(fastdds_network_xml(parsed("interface:rowmh-a0"), table));
  EXPECT_NE(xml.find("<interfaceWhiteList><address>10.232.0.1</address></interfaceWhiteList>"), std::string::npos)
      << xml;
  EXPECT_NE(xml.find("<participant profile_name=\"row_participant\">"), std::string::npos);
  EXPECT_NE(xml.find("<useBuiltinTransports>false</useBuiltinTransports>"), std::string::npos);
  EXPECT_NE(xml.find("<metatrafficMulticastLocatorList>"), std::string::npos);
  EXPECT_NE(xml.find("<address>239.255.0.1</address>"), std::string::npos);
  EXPECT_EQ(xml.find("127.0.0.1"), std::string::npos);
  EXPECT_EQ(xml.find("discoveryProtocol"), std::string::npos);
}

TEST(FastddsNetworkXml, PeersAreTheInitialPeersWithoutMulticast) {
  const auto xml = xml_or_error(fastdds_network_xml(parsed("peers:10.232.0.2,10.232.0.3@rowmh-a0"), table));
  EXPECT_NE(xml.find("<address>10.232.0.2</address>"), std::string::npos) << xml;
  EXPECT_NE(xml.find("<address>10.232.0.3</address>"), std::string::npos);
  EXPECT_EQ(xml.find("239.255.0.1"), std::string::npos);
  EXPECT_EQ(xml.find("MulticastLocatorList"), std::string::npos);
  EXPECT_NE(xml.find("<maxInitialPeersRange>" + std::to_string(peer_participants_per_host) + "<"), std::string::npos);
}

TEST(FastddsNetworkXml, DiscoveryServerMakesAClientOfServerZero) {
  const auto xml = xml_or_error(fastdds_network_xml(parsed("discovery-server:10.232.0.1:11811@rowmh-a0"), table));
  EXPECT_NE(xml.find("<discoveryProtocol>CLIENT</discoveryProtocol>"), std::string::npos) << xml;
  EXPECT_NE(xml.find("<RemoteServer prefix=\"44.53.00.5f.45.50.52.4f.53.49.4d.41\">"), std::string::npos);
  EXPECT_NE(xml.find("<address>10.232.0.1</address><port>11811</port>"), std::string::npos);
  EXPECT_EQ(xml.find("239.255.0.1"), std::string::npos);
}

TEST(FastddsNetworkXml, RefusesAnInterfaceWithoutAnAddress) {
  const auto r = fastdds_network_xml(parsed("interface:rowmh-zz"), table);
  ASSERT_TRUE(std::holds_alternative<Error>(r));
  EXPECT_NE(std::get<Error>(r).message.find("'rowmh-zz' has no IPv4 address"), std::string::npos);
}

TEST(InterfaceIpv4, FindsLoopbackAndNothingForAMissingInterface) {
  EXPECT_EQ(interface_ipv4("lo"), std::optional<std::string>("127.0.0.1"));
  EXPECT_EQ(interface_ipv4("rowmh-none"), std::nullopt);
}

TEST(UseNetwork, FillsTheTextForEachVendorAndNothingElse) {
  BackendConfig c;
  EXPECT_FALSE(use_network(parsed("interface:rowmh-a0"), "cyclonedds", c, table));
  EXPECT_NE(c.vendor_config_text.find("<CycloneDDS"), std::string::npos);
  EXPECT_TRUE(c.vendor_config_file.empty());

  BackendConfig f;
  EXPECT_FALSE(use_network(parsed("interface:rowmh-a0"), "fastdds", f, table));
  EXPECT_NE(f.vendor_config_text.find("<dds "), std::string::npos);

  BackendConfig untouched;
  EXPECT_FALSE(use_network(parsed("loopback"), "cyclonedds", untouched, table));
  EXPECT_FALSE(use_network(parsed("interface:rowmh-a0"), "inproc", untouched, table));
  EXPECT_TRUE(untouched.vendor_config_text.empty());
  EXPECT_EQ(untouched.liveliness_lease, BackendConfig{}.liveliness_lease);
}

TEST(UseNetwork, AcrossHostsTheLivelinessLeaseIsAtLeastTheNetworkOne) {
  for (const char* spec : {"interface:rowmh-a0", "peers:10.232.0.1@rowmh-a0"}) {
    for (const char* vendor : {"cyclonedds", "fastdds"}) {
      BackendConfig c;
      ASSERT_EQ(c.liveliness_lease, std::chrono::milliseconds{1000});
      EXPECT_FALSE(use_network(parsed(spec), vendor, c, table)) << spec << " " << vendor;
      EXPECT_EQ(c.liveliness_lease, network_liveliness_lease) << spec << " " << vendor;
    }
  }
  BackendConfig longer;
  longer.liveliness_lease = network_liveliness_lease * 2;  // a longer one of one's own stays
  EXPECT_FALSE(use_network(parsed("interface:rowmh-a0"), "cyclonedds", longer, table));
  EXPECT_EQ(longer.liveliness_lease, network_liveliness_lease * 2);
}

TEST(UseNetwork, RefusesAFileAndANetworkTogetherAndAnUnknownVendor) {
  BackendConfig c;
  c.vendor_config_file = "my.xml";
  const auto both = use_network(parsed("interface:rowmh-a0"), "cyclonedds", c, table);
  ASSERT_TRUE(both);
  EXPECT_NE(both->message.find("not both"), std::string::npos);
  EXPECT_TRUE(c.vendor_config_text.empty());

  BackendConfig d;
  const auto unknown = use_network(parsed("interface:rowmh-a0"), "opendds", d, table);
  ASSERT_TRUE(unknown);
  EXPECT_NE(unknown->message.find("no vendor 'opendds'"), std::string::npos);
}

TEST(UseNetwork, CycloneTakesTheGeneratedTextNotItsDefault) {
  const auto vendors = available_vendors();
  if (std::find(vendors.begin(), vendors.end(), std::string_view{"cyclonedds"}) == vendors.end()) {
    GTEST_SKIP() << "cyclonedds is not built in";
  }
  // An interface this host does not have: the shipped loopback default would open, the generated text must not.
  BackendConfig config;
  config.domain_id = g_domain;
  config.participant_name = "nowhere";
  ASSERT_FALSE(use_network(parsed("interface:rowmh-none"), "cyclonedds", config));
  const auto made = Transport::open("cyclonedds", config);
  EXPECT_TRUE(std::holds_alternative<Error>(made));
}

// --- over the vendors: two participants with the generated XML on lo find each other and carry a state ---

struct ExchangeCase {
  const char* name;
  const char* vendor;
  const char* spec;
};

class Exchange : public ::testing::TestWithParam<ExchangeCase> {};

TEST_P(Exchange, TwoParticipantsCarryAState) {
  const auto& c = GetParam();
  const auto vendors = available_vendors();
  if (std::find(vendors.begin(), vendors.end(), std::string_view{c.vendor}) == vendors.end()) {
    GTEST_SKIP() << c.vendor << " is not built in";
  }
  auto open = [&](const char* name) -> std::unique_ptr<Transport> {
    BackendConfig config;
    config.domain_id = g_domain;
    config.participant_name = name;
    if (auto e = use_network(parsed(c.spec), c.vendor, config)) {
      ADD_FAILURE() << e->message;
      return nullptr;
    }
    EXPECT_FALSE(config.vendor_config_text.empty());
    auto made = Transport::open(c.vendor, config);
    if (auto* e = std::get_if<Error>(&made)) {
      ADD_FAILURE() << c.vendor << " with " << c.spec << ": " << e->message;
      return nullptr;
    }
    return std::move(std::get<std::unique_ptr<Transport>>(made));
  };
  auto a = open("a");
  auto b = open("b");
  ASSERT_TRUE(a && b);
  VehicleState s;
  s.id = "a";
  s.seq = 1;
  s.position_m = 12.5;
  s.lane = 1;
  s.target_lane = 1;
  s.speed_mps = 20.0;
  // State topics are transient-local: written once, the state reaches b however late the two match.
  ASSERT_EQ(a->publish(s, Time{0}), Status::ok);
  std::vector<Incoming> got;
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds{15};
  const VehicleState* heard = nullptr;
  while (!heard && std::chrono::steady_clock::now() < until) {
    b->wait_for(std::chrono::milliseconds{50});
    b->drain(Time{0}, got);
    for (const auto& item : got) {
      const auto* m = std::get_if<Message>(&item);
      if (const auto* v = m ? std::get_if<VehicleState>(m) : nullptr; v && v->id == "a") heard = v;
    }
  }
  ASSERT_NE(heard, nullptr) << "b never heard a within 15 s over " << c.vendor << " with " << c.spec;
  EXPECT_EQ(heard->position_m, 12.5);
  EXPECT_EQ(heard->speed_mps, 20.0);
}

INSTANTIATE_TEST_SUITE_P(OnLoopback, Exchange,
                         ::testing::Values(ExchangeCase{"cyclonedds_interface", "cyclonedds", "interface:lo"},
                                           ExchangeCase{"cyclonedds_peers", "cyclonedds", "peers:127.0.0.1@lo"},
                                           ExchangeCase{"fastdds_interface", "fastdds", "interface:lo"},
                                           ExchangeCase{"fastdds_peers", "fastdds", "peers:127.0.0.1@lo"}),
                         [](const auto& named) { return std::string(named.param.name); });

}  // namespace
}  // namespace row::transport

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  for (int i = 1; i < argc; ++i) {
    if (std::strncmp(argv[i], "--domain=", 9) == 0) row::transport::g_domain = std::atoi(argv[i] + 9);
  }
  return RUN_ALL_TESTS();
}
