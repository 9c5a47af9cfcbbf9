<?xml version="1.0" encoding="UTF-8"?>
<!--
  Cyclone DDS for a fleet with one container per vehicle (docker/compose.yaml): the containers' own eth0 on the
  compose bridge network, with multicast discovery. Not for this development machine: here every participant binds
  to loopback (config/cyclonedds-loopback.xml, the default).
-->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain id="any">
    <General>
      <Interfaces>
        <NetworkInterface name="eth0" multicast="true"/>
      </Interfaces>
      <AllowMulticast>true</AllowMulticast>
    </General>
    <Discovery>
      <ParticipantIndex>none</ParticipantIndex>
      <SPDPInterval>1s</SPDPInterval>
    </Discovery>
    <Internal>
      <HeartbeatInterval min="5ms" minsched="10ms" max="100ms">20ms</HeartbeatInterval>
      <NackDelay>10ms</NackDelay>
    </Internal>
  </Domain>
</CycloneDDS>
