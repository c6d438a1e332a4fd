<?xml version="1.0" encoding="UTF-8"?>
<!-- A span over several hosts without multicast: name this host's interface and every host of
     the experiment as a unicast peer (replace the example addresses with your lab's).  Copy this
     file, edit it, and pass it with - -dds-config (or CYCLONEDDS_URI) to every node.
     With multicast available, AllowMulticast true and no Peers list also works. -->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain Id="any">
    <General>
      <Interfaces>
        <NetworkInterface name="eth0"/>
      </Interfaces>
      <AllowMulticast>false</AllowMulticast>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>60</MaxAutoParticipantIndex>
      <Peers>
        <Peer address="HOST_A_ADDRESS"/>
        <Peer address="HOST_B_ADDRESS"/>
      </Peers>
    </Discovery>
    <Internal>
      <Watermarks><WhcHigh>4MB</WhcHigh></Watermarks>  <!-- see loopback.xml -->
    </Internal>
  </Domain>
</CycloneDDS>
