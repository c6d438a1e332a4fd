<?xml version="1.0" encoding="UTF-8"?>
<!-- Cyclone DDS on loopback only: no multicast, discovery by unicast to 127.0.0.1, participant
     indices allocated automatically (every process of a span on one machine gets its own port).
     Used by the tests and, by default, by the launch scripts.  Select with CYCLONEDDS_URI or a
     node's - -dds-config option.  For several hosts see multihost.xml. -->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain Id="any">
    <General>
      <Interfaces>
        <NetworkInterface address="127.0.0.1"/>
      </Interfaces>
      <AllowMulticast>false</AllowMulticast>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>60</MaxAutoParticipantIndex>
      <Peers>
        <Peer address="127.0.0.1"/>
      </Peers>
    </Discovery>
  </Domain>
</CycloneDDS>
