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
    <Internal>
      <!-- A dropped packet of a reliable topic waits for the writer's next heartbeat: at the
           default 100 ms a 1 kHz loop would stall for 100 ms; 5 ms bounds the stall. -->
      <HeartbeatInterval min="2ms" minsched="5ms">5ms</HeartbeatInterval>
      <NackDelay>1ms</NackDelay>
      <!-- Bigger receive buffers drop fewer packets in bursts (up to the kernel's rmem_max). -->
      <SocketReceiveBufferSize min="default" max="4MB"/>
      <!-- A section's Load writer must not block while a dead recorder is still counted as a
           reader (until its lease ends): room for the motion source's recorder window
           (1024 steps of loads of ~200 B, see windloads-record - -help) in unacknowledged loads. -->
      <Watermarks><WhcHigh>4MB</WhcHigh></Watermarks>
    </Internal>
  </Domain>
</CycloneDDS>
