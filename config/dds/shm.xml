<?xml version="1.0" encoding="UTF-8"?>
<!-- loopback.xml plus Cyclone's shared-memory transport (iceoryx): samples of the topics that
     qualify travel through shared memory between processes on this machine. Needs the iceoryx
     daemon iox-roudi running (launch_scripts/bench.sh starts and stops it). Qualifying readers
     and writers: fixed-size types (all of windloads'), volatile, keep-last with a depth the
     iceoryx queues hold; keep-all (the Load topic, so that the recorder loses nothing) and the
     deadline QoS (Heartbeat) keep those topics on the network path. -->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain Id="any">
    <General>
      <Interfaces>
        <NetworkInterface address="127.0.0.1"/>
      </Interfaces>
      <AllowMulticast>false</AllowMulticast>
    </General>
    <SharedMemory>
      <Enable>true</Enable>
      <LogLevel>warn</LogLevel>
    </SharedMemory>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>60</MaxAutoParticipantIndex>
      <Peers>
        <Peer address="127.0.0.1"/>
      </Peers>
    </Discovery>
    <Internal>
      <HeartbeatInterval min="2ms" minsched="5ms">5ms</HeartbeatInterval>
      <NackDelay>1ms</NackDelay>
      <SocketReceiveBufferSize min="default" max="4MB"/>
      <Watermarks><WhcHigh>4MB</WhcHigh></Watermarks>  <!-- see loopback.xml -->
    </Internal>
  </Domain>
</CycloneDDS>
