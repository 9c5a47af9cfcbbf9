<?xml version="1.0" encoding="UTF-8"?>
<!--
  The row project's default Fast DDS configuration (Fast DDS 2.9.1): every packet stays on this host.

  Embedded into the fastdds backend at build time (row_embed_file). The backend takes, in this order: the XML
  generated for a network spec other than loopback (network_config.hpp, BackendConfig::vendor_config_text), else
  BackendConfig::vendor_config_file, else this file. A file of your own given as vendor_config_file must define a
  participant profile named "row_participant"; start from a copy of this one. docs/transport-fastdds.md explains
  each choice.

  - One transport, UDPv4, whitelisted to 127.0.0.1: every socket binds 127.0.0.1 and every multicast group is
    joined on lo only. The machine also has eth0; Fast DDS picks it when left to its defaults, and this project
    must never send there.
  - useBuiltinTransports false: no shared-memory transport, so a process killed with SIGKILL leaves no
    /dev/shm/fastrtps_* files behind (the backend also turns data sharing off on every endpoint).
  - Discovery: the standard SPDP multicast group 239.255.0.1 on lo (lo lacks the MULTICAST flag, but the kernel
    delivers multicast on it; Cyclone DDS discovers through the same group, so the vendors find each other), plus
    unicast initial peers on 127.0.0.1 for the first maxInitialPeersRange (4) participant ids of each domain, a
    fallback only: every announcement goes to each of those ports (and draws an ICMP "port unreachable" from each
    closed one), so a large range costs packets. The backend gives the multicast peer its port (Fast DDS 2.9.1
    would give it the unicast ports of the range).
  - User data: unicast on 127.0.0.1 only (no user multicast).
  - The domain id is not set here: the backend passes BackendConfig::domain_id. Nor is the participant lease, and
    the backend does not set it either: it is Fast DDS's default (20 s) unless a vendor file sets leaseDuration.
    A killed peer is found by the vehicle_state watch reader's deadline, BackendConfig::liveliness_lease
    (src/transport/fastdds/topic_qos.hpp).
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>row_udpv4_loopback</transport_id>
        <type>UDPv4</type>
        <interfaceWhiteList>
          <address>127.0.0.1</address>
        </interfaceWhiteList>
        <maxInitialPeersRange>4</maxInitialPeersRange>
      </transport_descriptor>
    </transport_descriptors>

    <participant profile_name="row_participant">
      <rtps>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports>
          <transport_id>row_udpv4_loopback</transport_id>
        </userTransports>
        <ignore_non_matching_locators>true</ignore_non_matching_locators>
        <builtin>
          <metatrafficUnicastLocatorList>
            <locator>
              <udpv4>
                <address>127.0.0.1</address>
              </udpv4>
            </locator>
          </metatrafficUnicastLocatorList>
          <metatrafficMulticastLocatorList>
            <locator>
              <udpv4>
                <address>239.255.0.1</address>
              </udpv4>
            </locator>
          </metatrafficMulticastLocatorList>
          <initialPeersList>
            <locator>
              <udpv4>
                <address>239.255.0.1</address>
              </udpv4>
            </locator>
            <locator>
              <udpv4>
                <address>127.0.0.1</address>
              </udpv4>
            </locator>
          </initialPeersList>
        </builtin>
        <defaultUnicastLocatorList>
          <locator>
            <udpv4>
              <address>127.0.0.1</address>
            </udpv4>
          </locator>
        </defaultUnicastLocatorList>
      </rtps>
    </participant>
  </profiles>
</dds>
