<?xml version="1.0" encoding="UTF-8"?>
<!--
  The row project's default Cyclone DDS configuration (Cyclone DDS 0.10.2): every packet stays on this host.

  Embedded into the cyclonedds backend at build time (row_embed_file). The backend takes, in this order: the XML
  generated for a network spec other than loopback (network_config.hpp, BackendConfig::vendor_config_text), else
  the text of BackendConfig::vendor_config_file, else this file. docs/transport-cyclonedds.md explains each choice.

  - Loopback only: "lo" is the one interface. The machine also has eth0; Cyclone picks it when left to its
    defaults, and this project must never send there.
  - multicast="true" overrides the missing MULTICAST flag of lo. Without it Cyclone falls back to unicast
    discovery with at most 10 participant indices and the 11th process on the host fails.
  - MulticastTimeToLive 0: even a multicast packet that somehow left on another interface would not pass a
    router. Loopback delivery on the host is not affected by the TTL.
  - Short heartbeat / NACK timings: a reliable sample lost on the way is repaired within tens of milliseconds,
    far inside the protocol's 3 s feedback window.
  - Domain id="any": one file for every domain id; the backend passes the id to dds_create_domain.
-->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain id="any">
    <General>
      <Interfaces>
        <NetworkInterface name="lo" multicast="true"/>
      </Interfaces>
      <AllowMulticast>true</AllowMulticast>
      <EnableMulticastLoopback>true</EnableMulticastLoopback>
      <MulticastTimeToLive>0</MulticastTimeToLive>
      <DontRoute>true</DontRoute>
    </General>
    <Discovery>
      <ParticipantIndex>none</ParticipantIndex>
      <SPDPInterval>1s</SPDPInterval>
    </Discovery>
    <Internal>
      <HeartbeatInterval min="5ms" minsched="10ms" max="100ms">20ms</HeartbeatInterval>
      <NackDelay>10ms</NackDelay>
      <AutoReschedNackDelay>200ms</AutoReschedNackDelay>
    </Internal>
    <Tracing>
      <Verbosity>warning</Verbosity>
      <OutputFile>stderr</OutputFile>
    </Tracing>
  </Domain>
</CycloneDDS>
