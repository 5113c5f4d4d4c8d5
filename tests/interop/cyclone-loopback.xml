<?xml version="1.0" encoding="UTF-8"?>
<!-- Cyclone DDS on loopback only, as the rovsim loop is (dds.loopback_only): the interface is
     127.0.0.1 and the loop's participants are found by unicast to the peer 127.0.0.1, at the
     discovery ports of participant indices 0..MaxAutoParticipantIndex (Fast DDS numbers its
     participants from 0 on each domain). Use: CYCLONEDDS_URI=file:///path/to/this/file -->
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
      <MaxAutoParticipantIndex>30</MaxAutoParticipantIndex>
      <Peers>
        <Peer address="127.0.0.1"/>
      </Peers>
    </Discovery>
  </Domain>
</CycloneDDS>
