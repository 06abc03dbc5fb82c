<?xml version='1.0' encoding='utf-8'?>
<UANodeSet xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd" xmlns:xsd="http://www.w3.org/2001/XMLSchema" xmlns="http://opcfoundation.org/UA/2011/03/UANodeSet.xsd">
  <NamespaceUris>
    <Uri>urn:fogwind:winder</Uri>
  </NamespaceUris>
  <Models>
    <Model ModelUri="urn:fogwind:winder" Version="3" PublicationDate="2026-12-25T00:00:00Z">
      <RequiredModel ModelUri="http://opcfoundation.org/UA/" Version="1.05.07" PublicationDate="2026-05-01T00:00:00Z" />
    </Model>
  </Models>
  <Aliases>
    <Alias Alias="Boolean">i=1</Alias>
    <Alias Alias="Int32">i=6</Alias>
    <Alias Alias="UInt32">i=7</Alias>
    <Alias Alias="Double">i=11</Alias>
    <Alias Alias="String">i=12</Alias>
    <Alias Alias="DateTime">i=13</Alias>
    <Alias Alias="Organizes">i=35</Alias>
    <Alias Alias="HasModellingRule">i=37</Alias>
    <Alias Alias="HasTypeDefinition">i=40</Alias>
    <Alias Alias="GeneratesEvent">i=41</Alias>
    <Alias Alias="HasSubtype">i=45</Alias>
    <Alias Alias="HasProperty">i=46</Alias>
    <Alias Alias="HasComponent">i=47</Alias>
    <Alias Alias="HasNotifier">i=48</Alias>
    <Alias Alias="Argument">i=296</Alias>
    <Alias Alias="Range">i=884</Alias>
    <Alias Alias="EUInformation">i=887</Alias>
    <Alias Alias="IdType">i=256</Alias>
    <Alias Alias="NumericRange">i=291</Alias>
  </Aliases>
  <UAObjectType NodeId="ns=1;s=MachineEventType" BrowseName="1:MachineEventType">
    <DisplayName>MachineEventType</DisplayName>
    <Description>every machine event: state transitions, clamps, refusals, faults</Description>
    <References>
      <Reference ReferenceType="HasSubtype" IsForward="false">i=2041</Reference>
      <Reference ReferenceType="HasProperty">ns=1;s=MachineEventType.Sequence</Reference>
      <Reference ReferenceType="HasProperty">ns=1;s=MachineEventType.MachineTime</Reference>
      <Reference ReferenceType="HasProperty">ns=1;s=MachineEventType.Kind</Reference>
      <Reference ReferenceType="HasProperty">ns=1;s=MachineEventType.Details</Reference>
      <Reference ReferenceType="HasProperty">ns=1;s=MachineEventType.SignalSequence</Reference>
    </References>
  </UAObjectType>
  <UAVariable NodeId="ns=1;s=MachineEventType.Details" BrowseName="1:Details" ParentNodeId="ns=1;s=MachineEventType" DataType="String">
    <DisplayName>Details</DisplayName>
    <Description>the event's other fields as a JSON object (SI where they carry a unit in their name, as the twin's)</Description>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=MachineEventType</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:String />
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=MachineEventType.Kind" BrowseName="1:Kind" ParentNodeId="ns=1;s=MachineEventType" DataType="String">
    <DisplayName>Kind</DisplayName>
    <Description>the event's kind (tension_state, clamp, refused, fault, checkpoint, ...)</Description>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=MachineEventType</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:String />
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=MachineEventType.MachineTime" BrowseName="1:MachineTime" ParentNodeId="ns=1;s=MachineEventType" DataType="Double">
    <DisplayName>MachineTime</DisplayName>
    <Description>machine time of the event [s] (unit: s)</Description>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=MachineEventType</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Double>0.0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=MachineEventType.Sequence" BrowseName="1:Sequence" ParentNodeId="ns=1;s=MachineEventType" DataType="UInt32">
    <DisplayName>Sequence</DisplayName>
    <Description>1, 2, ... in the order the machine emitted them (a gap is a lost event)</Description>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=MachineEventType</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:UInt32>0</uax:UInt32>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=MachineEventType.SignalSequence" BrowseName="1:SignalSequence" ParentNodeId="ns=1;s=MachineEventType" DataType="UInt32">
    <DisplayName>SignalSequence</DisplayName>
    <Description>Sequence of the last SignalBlock emitted before this event</Description>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=MachineEventType</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:UInt32>0</uax:UInt32>
    </Value>
  </UAVariable>
  <UAObject NodeId="ns=1;s=NamespaceMetadata" BrowseName="1:urn:fogwind:winder" ParentNodeId="i=11715">
    <DisplayName>urn:fogwind:winder</DisplayName>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">i=11715</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=11616</Reference>
      <Reference ReferenceType="HasProperty">ns=1;s=NamespaceMetadata.NamespaceUri</Reference>
      <Reference ReferenceType="HasProperty">ns=1;s=NamespaceMetadata.NamespaceVersion</Reference>
      <Reference ReferenceType="HasProperty">ns=1;s=NamespaceMetadata.NamespacePublicationDate</Reference>
      <Reference ReferenceType="HasProperty">ns=1;s=NamespaceMetadata.IsNamespaceSubset</Reference>
      <Reference ReferenceType="HasProperty">ns=1;s=NamespaceMetadata.StaticNodeIdTypes</Reference>
      <Reference ReferenceType="HasProperty">ns=1;s=NamespaceMetadata.StaticNumericNodeIdRange</Reference>
      <Reference ReferenceType="HasProperty">ns=1;s=NamespaceMetadata.StaticStringNodeIdPattern</Reference>
    </References>
  </UAObject>
  <UAVariable NodeId="ns=1;s=NamespaceMetadata.IsNamespaceSubset" BrowseName="0:IsNamespaceSubset" ParentNodeId="ns=1;s=NamespaceMetadata" DataType="Boolean">
    <DisplayName>IsNamespaceSubset</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=NamespaceMetadata</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:Boolean>false</uax:Boolean>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=NamespaceMetadata.NamespacePublicationDate" BrowseName="0:NamespacePublicationDate" ParentNodeId="ns=1;s=NamespaceMetadata" DataType="DateTime">
    <DisplayName>NamespacePublicationDate</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=NamespaceMetadata</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:DateTime>2026-12-25T00:00:00Z</uax:DateTime>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=NamespaceMetadata.NamespaceUri" BrowseName="0:NamespaceUri" ParentNodeId="ns=1;s=NamespaceMetadata" DataType="String">
    <DisplayName>NamespaceUri</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=NamespaceMetadata</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:String>urn:fogwind:winder</uax:String>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=NamespaceMetadata.NamespaceVersion" BrowseName="0:NamespaceVersion" ParentNodeId="ns=1;s=NamespaceMetadata" DataType="String">
    <DisplayName>NamespaceVersion</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=NamespaceMetadata</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:String>3</uax:String>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=NamespaceMetadata.StaticNodeIdTypes" BrowseName="0:StaticNodeIdTypes" ParentNodeId="ns=1;s=NamespaceMetadata" ValueRank="1" ArrayDimensions="0" DataType="IdType">
    <DisplayName>StaticNodeIdTypes</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=NamespaceMetadata</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ListOfInt32>
        <uax:Int32>1</uax:Int32>
      </uax:ListOfInt32>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=NamespaceMetadata.StaticNumericNodeIdRange" BrowseName="0:StaticNumericNodeIdRange" ParentNodeId="ns=1;s=NamespaceMetadata" ValueRank="1" ArrayDimensions="0" DataType="NumericRange">
    <DisplayName>StaticNumericNodeIdRange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=NamespaceMetadata</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ListOfString />
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=NamespaceMetadata.StaticStringNodeIdPattern" BrowseName="0:StaticStringNodeIdPattern" ParentNodeId="ns=1;s=NamespaceMetadata" DataType="String">
    <DisplayName>StaticStringNodeIdPattern</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=NamespaceMetadata</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:String>.+</uax:String>
    </Value>
  </UAVariable>
  <UAObjectType NodeId="ns=1;s=SignalBlockEventType" BrowseName="1:SignalBlockEventType">
    <DisplayName>SignalBlockEventType</DisplayName>
    <Description>one block of the 500 Hz signals, emitted after each block the controller commits</Description>
    <References>
      <Reference ReferenceType="HasSubtype" IsForward="false">i=2041</Reference>
      <Reference ReferenceType="HasProperty">ns=1;s=SignalBlockEventType.Sequence</Reference>
      <Reference ReferenceType="HasProperty">ns=1;s=SignalBlockEventType.EventSequence</Reference>
      <Reference ReferenceType="HasProperty">ns=1;s=SignalBlockEventType.SampleTime</Reference>
      <Reference ReferenceType="HasProperty">ns=1;s=SignalBlockEventType.ShaftAngle</Reference>
      <Reference ReferenceType="HasProperty">ns=1;s=SignalBlockEventType.ShaftSpeed</Reference>
      <Reference ReferenceType="HasProperty">ns=1;s=SignalBlockEventType.LoadCellA</Reference>
      <Reference ReferenceType="HasProperty">ns=1;s=SignalBlockEventType.LoadCellB</Reference>
      <Reference ReferenceType="HasProperty">ns=1;s=SignalBlockEventType.TensionA</Reference>
      <Reference ReferenceType="HasProperty">ns=1;s=SignalBlockEventType.TensionB</Reference>
      <Reference ReferenceType="HasProperty">ns=1;s=SignalBlockEventType.DancerA</Reference>
      <Reference ReferenceType="HasProperty">ns=1;s=SignalBlockEventType.DancerB</Reference>
      <Reference ReferenceType="HasProperty">ns=1;s=SignalBlockEventType.SpoolSpeedA</Reference>
      <Reference ReferenceType="HasProperty">ns=1;s=SignalBlockEventType.SpoolSpeedB</Reference>
    </References>
  </UAObjectType>
  <UAVariable NodeId="ns=1;s=SignalBlockEventType.DancerA" BrowseName="1:DancerA" ParentNodeId="ns=1;s=SignalBlockEventType" ValueRank="1" ArrayDimensions="0" DataType="Double">
    <DisplayName>DancerA</DisplayName>
    <Description>unit A dancer position [m] (unit: m)</Description>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=SignalBlockEventType</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:ListOfDouble />
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=SignalBlockEventType.DancerB" BrowseName="1:DancerB" ParentNodeId="ns=1;s=SignalBlockEventType" ValueRank="1" ArrayDimensions="0" DataType="Double">
    <DisplayName>DancerB</DisplayName>
    <Description>unit B dancer position [m] (unit: m)</Description>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=SignalBlockEventType</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:ListOfDouble />
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=SignalBlockEventType.EventSequence" BrowseName="1:EventSequence" ParentNodeId="ns=1;s=SignalBlockEventType" DataType="UInt32">
    <DisplayName>EventSequence</DisplayName>
    <Description>Sequence of the last MachineEvent emitted before this block</Description>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=SignalBlockEventType</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:UInt32>0</uax:UInt32>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=SignalBlockEventType.LoadCellA" BrowseName="1:LoadCellA" ParentNodeId="ns=1;s=SignalBlockEventType" ValueRank="1" ArrayDimensions="0" DataType="Double">
    <DisplayName>LoadCellA</DisplayName>
    <Description>unit A load-cell reading [N] (unit: N)</Description>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=SignalBlockEventType</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:ListOfDouble />
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=SignalBlockEventType.LoadCellB" BrowseName="1:LoadCellB" ParentNodeId="ns=1;s=SignalBlockEventType" ValueRank="1" ArrayDimensions="0" DataType="Double">
    <DisplayName>LoadCellB</DisplayName>
    <Description>unit B load-cell reading [N] (unit: N)</Description>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=SignalBlockEventType</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:ListOfDouble />
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=SignalBlockEventType.SampleTime" BrowseName="1:SampleTime" ParentNodeId="ns=1;s=SignalBlockEventType" ValueRank="1" ArrayDimensions="0" DataType="Double">
    <DisplayName>SampleTime</DisplayName>
    <Description>machine time of each 500 Hz sample [s] (unit: s)</Description>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=SignalBlockEventType</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:ListOfDouble />
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=SignalBlockEventType.Sequence" BrowseName="1:Sequence" ParentNodeId="ns=1;s=SignalBlockEventType" DataType="UInt32">
    <DisplayName>Sequence</DisplayName>
    <Description>1, 2, ... per block (a gap is a lost block)</Description>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=SignalBlockEventType</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:UInt32>0</uax:UInt32>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=SignalBlockEventType.ShaftAngle" BrowseName="1:ShaftAngle" ParentNodeId="ns=1;s=SignalBlockEventType" ValueRank="1" ArrayDimensions="0" DataType="Double">
    <DisplayName>ShaftAngle</DisplayName>
    <Description>main-shaft angle, unwrapped [rad] (unit: rad)</Description>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=SignalBlockEventType</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:ListOfDouble />
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=SignalBlockEventType.ShaftSpeed" BrowseName="1:ShaftSpeed" ParentNodeId="ns=1;s=SignalBlockEventType" ValueRank="1" ArrayDimensions="0" DataType="Double">
    <DisplayName>ShaftSpeed</DisplayName>
    <Description>main-shaft speed [rad/s] (unit: rad/s)</Description>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=SignalBlockEventType</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:ListOfDouble />
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=SignalBlockEventType.SpoolSpeedA" BrowseName="1:SpoolSpeedA" ParentNodeId="ns=1;s=SignalBlockEventType" ValueRank="1" ArrayDimensions="0" DataType="Double">
    <DisplayName>SpoolSpeedA</DisplayName>
    <Description>unit A supply-spool speed [rad/s] (NaN: not measured) (unit: rad/s)</Description>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=SignalBlockEventType</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:ListOfDouble />
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=SignalBlockEventType.SpoolSpeedB" BrowseName="1:SpoolSpeedB" ParentNodeId="ns=1;s=SignalBlockEventType" ValueRank="1" ArrayDimensions="0" DataType="Double">
    <DisplayName>SpoolSpeedB</DisplayName>
    <Description>unit B supply-spool speed [rad/s] (NaN: not measured) (unit: rad/s)</Description>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=SignalBlockEventType</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:ListOfDouble />
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=SignalBlockEventType.TensionA" BrowseName="1:TensionA" ParentNodeId="ns=1;s=SignalBlockEventType" ValueRank="1" ArrayDimensions="0" DataType="Double">
    <DisplayName>TensionA</DisplayName>
    <Description>unit A true fiber tension [N] (the twin's; NaN on hardware) (unit: N)</Description>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=SignalBlockEventType</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:ListOfDouble />
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=SignalBlockEventType.TensionB" BrowseName="1:TensionB" ParentNodeId="ns=1;s=SignalBlockEventType" ValueRank="1" ArrayDimensions="0" DataType="Double">
    <DisplayName>TensionB</DisplayName>
    <Description>unit B true fiber tension [N] (the twin's; NaN on hardware) (unit: N)</Description>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=SignalBlockEventType</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:ListOfDouble />
    </Value>
  </UAVariable>
  <UAObject NodeId="ns=1;s=Winder" BrowseName="1:Winder" ParentNodeId="i=85" EventNotifier="1">
    <DisplayName>Winder</DisplayName>
    <Description>fiber-optic-gyroscope coil winder</Description>
    <References>
      <Reference ReferenceType="Organizes" IsForward="false">i=85</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=58</Reference>
      <Reference ReferenceType="HasComponent">ns=1;s=Winder.Identification</Reference>
      <Reference ReferenceType="HasComponent">ns=1;s=Winder.MachineryBuildingBlocks</Reference>
      <Reference ReferenceType="HasComponent">ns=1;s=Winder.MachineTime</Reference>
      <Reference ReferenceType="HasComponent">ns=1;s=Winder.Powered</Reference>
      <Reference ReferenceType="HasComponent">ns=1;s=Winder.Fault</Reference>
      <Reference ReferenceType="HasComponent">ns=1;s=Winder.FaultKind</Reference>
      <Reference ReferenceType="HasComponent">ns=1;s=Winder.FaultTarget</Reference>
      <Reference ReferenceType="HasComponent">ns=1;s=Winder.EmergencyStop</Reference>
      <Reference ReferenceType="HasComponent">ns=1;s=Winder.Held</Reference>
      <Reference ReferenceType="HasComponent">ns=1;s=Winder.MachineConfiguration</Reference>
      <Reference ReferenceType="HasComponent">ns=1;s=Winder.Axes</Reference>
      <Reference ReferenceType="HasComponent">ns=1;s=Winder.SupplyUnits</Reference>
      <Reference ReferenceType="HasComponent">ns=1;s=Winder.MainShaft</Reference>
      <Reference ReferenceType="HasComponent">ns=1;s=Winder.RideClamps</Reference>
      <Reference ReferenceType="HasComponent">ns=1;s=Winder.Relays</Reference>
      <Reference ReferenceType="HasComponent">ns=1;s=Winder.Events</Reference>
      <Reference ReferenceType="HasComponent">ns=1;s=Winder.Heartbeat</Reference>
      <Reference ReferenceType="HasComponent">ns=1;s=Winder.Commands</Reference>
      <Reference ReferenceType="HasNotifier" IsForward="false">i=2253</Reference>
      <Reference ReferenceType="GeneratesEvent">ns=1;s=MachineEventType</Reference>
      <Reference ReferenceType="GeneratesEvent">ns=1;s=SignalBlockEventType</Reference>
    </References>
  </UAObject>
  <UAObject NodeId="ns=1;s=Winder.Axes" BrowseName="1:Axes" ParentNodeId="ns=1;s=Winder">
    <DisplayName>Axes</DisplayName>
    <Description>Axes</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=58</Reference>
      <Reference ReferenceType="HasComponent">ns=1;s=Winder.Axes.X</Reference>
      <Reference ReferenceType="HasComponent">ns=1;s=Winder.Axes.Y</Reference>
      <Reference ReferenceType="HasComponent">ns=1;s=Winder.Axes.Z</Reference>
      <Reference ReferenceType="HasComponent">ns=1;s=Winder.Axes.A</Reference>
      <Reference ReferenceType="HasComponent">ns=1;s=Winder.Axes.B</Reference>
    </References>
  </UAObject>
  <UAObject NodeId="ns=1;s=Winder.Axes.A" BrowseName="1:A" ParentNodeId="ns=1;s=Winder.Axes">
    <DisplayName>A</DisplayName>
    <Description>A</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.Axes</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=58</Reference>
      <Reference ReferenceType="HasComponent">ns=1;s=Winder.Axes.A.Position</Reference>
      <Reference ReferenceType="HasComponent">ns=1;s=Winder.Axes.A.Homed</Reference>
      <Reference ReferenceType="HasComponent">ns=1;s=Winder.Axes.A.Enabled</Reference>
      <Reference ReferenceType="HasComponent">ns=1;s=Winder.Axes.A.Fault</Reference>
    </References>
  </UAObject>
  <UAVariable NodeId="ns=1;s=Winder.Axes.A.Enabled" BrowseName="1:Enabled" ParentNodeId="ns=1;s=Winder.Axes.A" DataType="Boolean">
    <DisplayName>Enabled</DisplayName>
    <Description>axis a drive enabled</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.Axes.A</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
    <Value>
      <uax:Boolean>false</uax:Boolean>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.Axes.A.Fault" BrowseName="1:Fault" ParentNodeId="ns=1;s=Winder.Axes.A" DataType="Boolean">
    <DisplayName>Fault</DisplayName>
    <Description>axis a drive faulted</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.Axes.A</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
    <Value>
      <uax:Boolean>false</uax:Boolean>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.Axes.A.Homed" BrowseName="1:Homed" ParentNodeId="ns=1;s=Winder.Axes.A" DataType="Boolean">
    <DisplayName>Homed</DisplayName>
    <Description>axis a homed since power-on</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.Axes.A</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
    <Value>
      <uax:Boolean>false</uax:Boolean>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.Axes.A.Position" BrowseName="1:Position" ParentNodeId="ns=1;s=Winder.Axes.A" DataType="Double">
    <DisplayName>Position</DisplayName>
    <Description>axis a position (encoder) [rad]</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.Axes.A</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=17570</Reference>
      <Reference ReferenceType="HasProperty">ns=1;s=Winder.Axes.A.Position.EngineeringUnits</Reference>
      <Reference ReferenceType="HasProperty">ns=1;s=Winder.Axes.A.Position.EURange</Reference>
    </References>
    <Value>
      <uax:Double>0.0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.Axes.A.Position.EURange" BrowseName="0:EURange" ParentNodeId="ns=1;s=Winder.Axes.A.Position" DataType="Range">
    <DisplayName>EURange</DisplayName>
    <Description>the range the value is expected in [its unit]</Description>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.Axes.A.Position</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject>
        <uax:TypeId>
          <uax:Identifier>i=885</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:Range>
            <uax:Low>-3.490658503988659</uax:Low>
            <uax:High>3.490658503988659</uax:High>
          </uax:Range>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.Axes.A.Position.EngineeringUnits" BrowseName="0:EngineeringUnits" ParentNodeId="ns=1;s=Winder.Axes.A.Position" DataType="EUInformation">
    <DisplayName>EngineeringUnits</DisplayName>
    <Description>unit (UNECE code)</Description>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.Axes.A.Position</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject>
        <uax:TypeId>
          <uax:Identifier>i=888</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:EUInformation>
            <uax:NamespaceUri>http://www.opcfoundation.org/UA/units/un/cefact</uax:NamespaceUri>
            <uax:UnitId>4405297</uax:UnitId>
            <uax:DisplayName>
              <uax:Locale>en</uax:Locale>
              <uax:Text>rad</uax:Text>
            </uax:DisplayName>
            <uax:Description>
              <uax:Locale>en</uax:Locale>
              <uax:Text>radian</uax:Text>
            </uax:Description>
          </uax:EUInformation>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAObject NodeId="ns=1;s=Winder.Axes.B" BrowseName="1:B" ParentNodeId="ns=1;s=Winder.Axes">
    <DisplayName>B</DisplayName>
    <Description>B</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.Axes</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=58</Reference>
      <Reference ReferenceType="HasComponent">ns=1;s=Winder.Axes.B.Position</Reference>
      <Reference ReferenceType="HasComponent">ns=1;s=Winder.Axes.B.Homed</Reference>
      <Reference ReferenceType="HasComponent">ns=1;s=Winder.Axes.B.Enabled</Reference>
      <Reference ReferenceType="HasComponent">ns=1;s=Winder.Axes.B.Fault</Reference>
    </References>
  </UAObject>
  <UAVariable NodeId="ns=1;s=Winder.Axes.B.Enabled" BrowseName="1:Enabled" ParentNodeId="ns=1;s=Winder.Axes.B" DataType="Boolean">
    <DisplayName>Enabled</DisplayName>
    <Description>axis b drive enabled</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.Axes.B</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
    <Value>
      <uax:Boolean>false</uax:Boolean>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.Axes.B.Fault" BrowseName="1:Fault" ParentNodeId="ns=1;s=Winder.Axes.B" DataType="Boolean">
    <DisplayName>Fault</DisplayName>
    <Description>axis b drive faulted</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.Axes.B</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
    <Value>
      <uax:Boolean>false</uax:Boolean>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.Axes.B.Homed" BrowseName="1:Homed" ParentNodeId="ns=1;s=Winder.Axes.B" DataType="Boolean">
    <DisplayName>Homed</DisplayName>
    <Description>axis b homed since power-on</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.Axes.B</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
    <Value>
      <uax:Boolean>false</uax:Boolean>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.Axes.B.Position" BrowseName="1:Position" ParentNodeId="ns=1;s=Winder.Axes.B" DataType="Double">
    <DisplayName>Position</DisplayName>
    <Description>axis b position (encoder) [rad]</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.Axes.B</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=17570</Reference>
      <Reference ReferenceType="HasProperty">ns=1;s=Winder.Axes.B.Position.EngineeringUnits</Reference>
      <Reference ReferenceType="HasProperty">ns=1;s=Winder.Axes.B.Position.EURange</Reference>
    </References>
    <Value>
      <uax:Double>0.0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.Axes.B.Position.EURange" BrowseName="0:EURange" ParentNodeId="ns=1;s=Winder.Axes.B.Position" DataType="Range">
    <DisplayName>EURange</DisplayName>
    <Description>the range the value is expected in [its unit]</Description>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.Axes.B.Position</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject>
        <uax:TypeId>
          <uax:Identifier>i=885</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:Range>
            <uax:Low>-3.3161255787892263</uax:Low>
            <uax:High>3.3161255787892263</uax:High>
          </uax:Range>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.Axes.B.Position.EngineeringUnits" BrowseName="0:EngineeringUnits" ParentNodeId="ns=1;s=Winder.Axes.B.Position" DataType="EUInformation">
    <DisplayName>EngineeringUnits</DisplayName>
    <Description>unit (UNECE code)</Description>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.Axes.B.Position</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject>
        <uax:TypeId>
          <uax:Identifier>i=888</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:EUInformation>
            <uax:NamespaceUri>http://www.opcfoundation.org/UA/units/un/cefact</uax:NamespaceUri>
            <uax:UnitId>4405297</uax:UnitId>
            <uax:DisplayName>
              <uax:Locale>en</uax:Locale>
              <uax:Text>rad</uax:Text>
            </uax:DisplayName>
            <uax:Description>
              <uax:Locale>en</uax:Locale>
              <uax:Text>radian</uax:Text>
            </uax:Description>
          </uax:EUInformation>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAObject NodeId="ns=1;s=Winder.Axes.X" BrowseName="1:X" ParentNodeId="ns=1;s=Winder.Axes">
    <DisplayName>X</DisplayName>
    <Description>X</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.Axes</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=58</Reference>
      <Reference ReferenceType="HasComponent">ns=1;s=Winder.Axes.X.Position</Reference>
      <Reference ReferenceType="HasComponent">ns=1;s=Winder.Axes.X.Homed</Reference>
      <Reference ReferenceType="HasComponent">ns=1;s=Winder.Axes.X.Enabled</Reference>
      <Reference ReferenceType="HasComponent">ns=1;s=Winder.Axes.X.Fault</Reference>
    </References>
  </UAObject>
  <UAVariable NodeId="ns=1;s=Winder.Axes.X.Enabled" BrowseName="1:Enabled" ParentNodeId="ns=1;s=Winder.Axes.X" DataType="Boolean">
    <DisplayName>Enabled</DisplayName>
    <Description>axis x drive enabled</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.Axes.X</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
    <Value>
      <uax:Boolean>false</uax:Boolean>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.Axes.X.Fault" BrowseName="1:Fault" ParentNodeId="ns=1;s=Winder.Axes.X" DataType="Boolean">
    <DisplayName>Fault</DisplayName>
    <Description>axis x drive faulted</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.Axes.X</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
    <Value>
      <uax:Boolean>false</uax:Boolean>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.Axes.X.Homed" BrowseName="1:Homed" ParentNodeId="ns=1;s=Winder.Axes.X" DataType="Boolean">
    <DisplayName>Homed</DisplayName>
    <Description>axis x homed since power-on</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.Axes.X</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
    <Value>
      <uax:Boolean>false</uax:Boolean>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.Axes.X.Position" BrowseName="1:Position" ParentNodeId="ns=1;s=Winder.Axes.X" DataType="Double">
    <DisplayName>Position</DisplayName>
    <Description>axis x position (encoder) [m]</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.Axes.X</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=17570</Reference>
      <Reference ReferenceType="HasProperty">ns=1;s=Winder.Axes.X.Position.EngineeringUnits</Reference>
      <Reference ReferenceType="HasProperty">ns=1;s=Winder.Axes.X.Position.EURange</Reference>
    </References>
    <Value>
      <uax:Double>0.0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.Axes.X.Position.EURange" BrowseName="0:EURange" ParentNodeId="ns=1;s=Winder.Axes.X.Position" DataType="Range">
    <DisplayName>EURange</DisplayName>
    <Description>the range the value is expected in [its unit]</Description>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.Axes.X.Position</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject>
        <uax:TypeId>
          <uax:Identifier>i=885</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:Range>
            <uax:Low>-0.15</uax:Low>
            <uax:High>0.15</uax:High>
          </uax:Range>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.Axes.X.Position.EngineeringUnits" BrowseName="0:EngineeringUnits" ParentNodeId="ns=1;s=Winder.Axes.X.Position" DataType="EUInformation">
    <DisplayName>EngineeringUnits</DisplayName>
    <Description>unit (UNECE code)</Description>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.Axes.X.Position</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject>
        <uax:TypeId>
          <uax:Identifier>i=888</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:EUInformation>
            <uax:NamespaceUri>http://www.opcfoundation.org/UA/units/un/cefact</uax:NamespaceUri>
            <uax:UnitId>5067858</uax:UnitId>
            <uax:DisplayName>
              <uax:Locale>en</uax:Locale>
              <uax:Text>m</uax:Text>
            </uax:DisplayName>
            <uax:Description>
              <uax:Locale>en</uax:Locale>
              <uax:Text>metre</uax:Text>
            </uax:Description>
          </uax:EUInformation>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAObject NodeId="ns=1;s=Winder.Axes.Y" BrowseName="1:Y" ParentNodeId="ns=1;s=Winder.Axes">
    <DisplayName>Y</DisplayName>
    <Description>Y</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.Axes</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=58</Reference>
      <Reference ReferenceType="HasComponent">ns=1;s=Winder.Axes.Y.Position</Reference>
      <Reference ReferenceType="HasComponent">ns=1;s=Winder.Axes.Y.Homed</Reference>
      <Reference ReferenceType="HasComponent">ns=1;s=Winder.Axes.Y.Enabled</Reference>
      <Reference ReferenceType="HasComponent">ns=1;s=Winder.Axes.Y.Fault</Reference>
    </References>
  </UAObject>
  <UAVariable NodeId="ns=1;s=Winder.Axes.Y.Enabled" BrowseName="1:Enabled" ParentNodeId="ns=1;s=Winder.Axes.Y" DataType="Boolean">
    <DisplayName>Enabled</DisplayName>
    <Description>axis y drive enabled</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.Axes.Y</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
    <Value>
      <uax:Boolean>false</uax:Boolean>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.Axes.Y.Fault" BrowseName="1:Fault" ParentNodeId="ns=1;s=Winder.Axes.Y" DataType="Boolean">
    <DisplayName>Fault</DisplayName>
    <Description>axis y drive faulted</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.Axes.Y</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
    <Value>
      <uax:Boolean>false</uax:Boolean>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.Axes.Y.Homed" BrowseName="1:Homed" ParentNodeId="ns=1;s=Winder.Axes.Y" DataType="Boolean">
    <DisplayName>Homed</DisplayName>
    <Description>axis y homed since power-on</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.Axes.Y</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
    <Value>
      <uax:Boolean>false</uax:Boolean>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.Axes.Y.Position" BrowseName="1:Position" ParentNodeId="ns=1;s=Winder.Axes.Y" DataType="Double">
    <DisplayName>Position</DisplayName>
    <Description>axis y position (encoder) [m]</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.Axes.Y</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=17570</Reference>
      <Reference ReferenceType="HasProperty">ns=1;s=Winder.Axes.Y.Position.EngineeringUnits</Reference>
      <Reference ReferenceType="HasProperty">ns=1;s=Winder.Axes.Y.Position.EURange</Reference>
    </References>
    <Value>
      <uax:Double>0.0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.Axes.Y.Position.EURange" BrowseName="0:EURange" ParentNodeId="ns=1;s=Winder.Axes.Y.Position" DataType="Range">
    <DisplayName>EURange</DisplayName>
    <Description>the range the value is expected in [its unit]</Description>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.Axes.Y.Position</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject>
        <uax:TypeId>
          <uax:Identifier>i=885</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:Range>
            <uax:Low>-0.3</uax:Low>
            <uax:High>0.3</uax:High>
          </uax:Range>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.Axes.Y.Position.EngineeringUnits" BrowseName="0:EngineeringUnits" ParentNodeId="ns=1;s=Winder.Axes.Y.Position" DataType="EUInformation">
    <DisplayName>EngineeringUnits</DisplayName>
    <Description>unit (UNECE code)</Description>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.Axes.Y.Position</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject>
        <uax:TypeId>
          <uax:Identifier>i=888</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:EUInformation>
            <uax:NamespaceUri>http://www.opcfoundation.org/UA/units/un/cefact</uax:NamespaceUri>
            <uax:UnitId>5067858</uax:UnitId>
            <uax:DisplayName>
              <uax:Locale>en</uax:Locale>
              <uax:Text>m</uax:Text>
            </uax:DisplayName>
            <uax:Description>
              <uax:Locale>en</uax:Locale>
              <uax:Text>metre</uax:Text>
            </uax:Description>
          </uax:EUInformation>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAObject NodeId="ns=1;s=Winder.Axes.Z" BrowseName="1:Z" ParentNodeId="ns=1;s=Winder.Axes">
    <DisplayName>Z</DisplayName>
    <Description>Z</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.Axes</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=58</Reference>
      <Reference ReferenceType="HasComponent">ns=1;s=Winder.Axes.Z.Position</Reference>
      <Reference ReferenceType="HasComponent">ns=1;s=Winder.Axes.Z.Homed</Reference>
      <Reference ReferenceType="HasComponent">ns=1;s=Winder.Axes.Z.Enabled</Reference>
      <Reference ReferenceType="HasComponent">ns=1;s=Winder.Axes.Z.Fault</Reference>
    </References>
  </UAObject>
  <UAVariable NodeId="ns=1;s=Winder.Axes.Z.Enabled" BrowseName="1:Enabled" ParentNodeId="ns=1;s=Winder.Axes.Z" DataType="Boolean">
    <DisplayName>Enabled</DisplayName>
    <Description>axis z drive enabled</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.Axes.Z</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
    <Value>
      <uax:Boolean>false</uax:Boolean>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.Axes.Z.Fault" BrowseName="1:Fault" ParentNodeId="ns=1;s=Winder.Axes.Z" DataType="Boolean">
    <DisplayName>Fault</DisplayName>
    <Description>axis z drive faulted</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.Axes.Z</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
    <Value>
      <uax:Boolean>false</uax:Boolean>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.Axes.Z.Homed" BrowseName="1:Homed" ParentNodeId="ns=1;s=Winder.Axes.Z" DataType="Boolean">
    <DisplayName>Homed</DisplayName>
    <Description>axis z homed since power-on</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.Axes.Z</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
    <Value>
      <uax:Boolean>false</uax:Boolean>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.Axes.Z.Position" BrowseName="1:Position" ParentNodeId="ns=1;s=Winder.Axes.Z" DataType="Double">
    <DisplayName>Position</DisplayName>
    <Description>axis z position (encoder) [m]</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.Axes.Z</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=17570</Reference>
      <Reference ReferenceType="HasProperty">ns=1;s=Winder.Axes.Z.Position.EngineeringUnits</Reference>
      <Reference ReferenceType="HasProperty">ns=1;s=Winder.Axes.Z.Position.EURange</Reference>
    </References>
    <Value>
      <uax:Double>0.0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.Axes.Z.Position.EURange" BrowseName="0:EURange" ParentNodeId="ns=1;s=Winder.Axes.Z.Position" DataType="Range">
    <DisplayName>EURange</DisplayName>
    <Description>the range the value is expected in [its unit]</Description>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.Axes.Z.Position</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject>
        <uax:TypeId>
          <uax:Identifier>i=885</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:Range>
            <uax:Low>-0.3</uax:Low>
            <uax:High>0.3</uax:High>
          </uax:Range>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.Axes.Z.Position.EngineeringUnits" BrowseName="0:EngineeringUnits" ParentNodeId="ns=1;s=Winder.Axes.Z.Position" DataType="EUInformation">
    <DisplayName>EngineeringUnits</DisplayName>
    <Description>unit (UNECE code)</Description>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.Axes.Z.Position</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject>
        <uax:TypeId>
          <uax:Identifier>i=888</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:EUInformation>
            <uax:NamespaceUri>http://www.opcfoundation.org/UA/units/un/cefact</uax:NamespaceUri>
            <uax:UnitId>5067858</uax:UnitId>
            <uax:DisplayName>
              <uax:Locale>en</uax:Locale>
              <uax:Text>m</uax:Text>
            </uax:DisplayName>
            <uax:Description>
              <uax:Locale>en</uax:Locale>
              <uax:Text>metre</uax:Text>
            </uax:Description>
          </uax:EUInformation>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAObject NodeId="ns=1;s=Winder.Commands" BrowseName="1:Commands" ParentNodeId="ns=1;s=Winder">
    <DisplayName>Commands</DisplayName>
    <Description>Commands</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=58</Reference>
      <Reference ReferenceType="HasComponent">ns=1;s=Winder.Commands.Checkpoint</Reference>
      <Reference ReferenceType="HasComponent">ns=1;s=Winder.Commands.Clamp</Reference>
      <Reference ReferenceType="HasComponent">ns=1;s=Winder.Commands.Couple</Reference>
      <Reference ReferenceType="HasComponent">ns=1;s=Winder.Commands.Decouple</Reference>
      <Reference ReferenceType="HasComponent">ns=1;s=Winder.Commands.Dwell</Reference>
      <Reference ReferenceType="HasComponent">ns=1;s=Winder.Commands.Home</Reference>
      <Reference ReferenceType="HasComponent">ns=1;s=Winder.Commands.InjectFault</Reference>
      <Reference ReferenceType="HasComponent">ns=1;s=Winder.Commands.Move</Reference>
      <Reference ReferenceType="HasComponent">ns=1;s=Winder.Commands.Position</Reference>
      <Reference ReferenceType="HasComponent">ns=1;s=Winder.Commands.SafeStop</Reference>
      <Reference ReferenceType="HasComponent">ns=1;s=Winder.Commands.SetAcceleration</Reference>
      <Reference ReferenceType="HasComponent">ns=1;s=Winder.Commands.SetBrake</Reference>
      <Reference ReferenceType="HasComponent">ns=1;s=Winder.Commands.SetController</Reference>
      <Reference ReferenceType="HasComponent">ns=1;s=Winder.Commands.SetFeedforward</Reference>
      <Reference ReferenceType="HasComponent">ns=1;s=Winder.Commands.SetGains</Reference>
      <Reference ReferenceType="HasComponent">ns=1;s=Winder.Commands.SetJogZone</Reference>
      <Reference ReferenceType="HasComponent">ns=1;s=Winder.Commands.SetSlowZoneSpeed</Reference>
      <Reference ReferenceType="HasComponent">ns=1;s=Winder.Commands.SetSpool</Reference>
      <Reference ReferenceType="HasComponent">ns=1;s=Winder.Commands.SetTensionSetpoint</Reference>
      <Reference ReferenceType="HasComponent">ns=1;s=Winder.Commands.SetTensionState</Reference>
      <Reference ReferenceType="HasComponent">ns=1;s=Winder.Commands.SetWindingSpeed</Reference>
      <Reference ReferenceType="HasComponent">ns=1;s=Winder.Commands.SwitchRelays</Reference>
      <Reference ReferenceType="HasComponent">ns=1;s=Winder.Commands.Unclamp</Reference>
      <Reference ReferenceType="HasComponent">ns=1;s=Winder.Commands.WindLayer</Reference>
      <Reference ReferenceType="HasComponent">ns=1;s=Winder.Commands.WindTurns</Reference>
      <Reference ReferenceType="HasComponent">ns=1;s=Winder.Commands.PowerOn</Reference>
      <Reference ReferenceType="HasComponent">ns=1;s=Winder.Commands.Restore</Reference>
      <Reference ReferenceType="HasComponent">ns=1;s=Winder.Commands.RequestHold</Reference>
      <Reference ReferenceType="HasComponent">ns=1;s=Winder.Commands.ResumeHold</Reference>
      <Reference ReferenceType="HasComponent">ns=1;s=Winder.Commands.EmergencyStop</Reference>
      <Reference ReferenceType="HasComponent">ns=1;s=Winder.Commands.ClearFaults</Reference>
    </References>
  </UAObject>
  <UAMethod NodeId="ns=1;s=Winder.Commands.Checkpoint" BrowseName="1:Checkpoint" ParentNodeId="ns=1;s=Winder.Commands">
    <DisplayName>Checkpoint</DisplayName>
    <Description>A completed stage (normally a layer): the state a faulted run resumes from.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.Commands</Reference>
      <Reference ReferenceType="HasProperty">ns=1;s=Winder.Commands.Checkpoint.InputArguments</Reference>
      <Reference ReferenceType="HasProperty">ns=1;s=Winder.Commands.Checkpoint.OutputArguments</Reference>
    </References>
  </UAMethod>
  <UAVariable NodeId="ns=1;s=Winder.Commands.Checkpoint.InputArguments" BrowseName="0:InputArguments" ParentNodeId="ns=1;s=Winder.Commands.Checkpoint" ValueRank="1" ArrayDimensions="0" DataType="Argument">
    <DisplayName>InputArguments</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.Commands.Checkpoint</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:ListOfExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>label</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=12</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>name of the completed stage (normally the layer)</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
      </uax:ListOfExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.Commands.Checkpoint.OutputArguments" BrowseName="0:OutputArguments" ParentNodeId="ns=1;s=Winder.Commands.Checkpoint" ValueRank="1" ArrayDimensions="0" DataType="Argument">
    <DisplayName>OutputArguments</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.Commands.Checkpoint</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:ListOfExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>Status</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=6</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>0 done, 1 refused (nothing moved), 2 fault (the machine is in its safe state), 3 aborted (held at a safe point, at rest)</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>Message</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=12</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>the controller's message for a refusal, fault or abort ("" when done)</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>MachineTime</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=11</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>machine time when the command ended [s]</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>EventSequence</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=7</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>sequence number of the last MachineEvent the command emitted</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>SignalSequence</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=7</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>sequence number of the last SignalBlock the command emitted</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>Data</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=12</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>JSON result: the machine snapshot for Checkpoint, else ""</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
      </uax:ListOfExtensionObject>
    </Value>
  </UAVariable>
  <UAMethod NodeId="ns=1;s=Winder.Commands.Clamp" BrowseName="1:Clamp" ParentNodeId="ns=1;s=Winder.Commands">
    <DisplayName>Clamp</DisplayName>
    <Description>Close the ride clamp ``unit`` is docked at (``ride``: 1 or 2 expected, refused if
it is docked at the other; None: whichever).</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.Commands</Reference>
      <Reference ReferenceType="HasProperty">ns=1;s=Winder.Commands.Clamp.InputArguments</Reference>
      <Reference ReferenceType="HasProperty">ns=1;s=Winder.Commands.Clamp.OutputArguments</Reference>
    </References>
  </UAMethod>
  <UAVariable NodeId="ns=1;s=Winder.Commands.Clamp.InputArguments" BrowseName="0:InputArguments" ParentNodeId="ns=1;s=Winder.Commands.Clamp" ValueRank="1" ArrayDimensions="0" DataType="Argument">
    <DisplayName>InputArguments</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.Commands.Clamp</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:ListOfExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>unit</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=12</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>supply unit: A or B</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>ride</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=6</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>optional: ride clamp expected: 1 or 2 (absent, 0: whichever the unit is docked at)</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
      </uax:ListOfExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.Commands.Clamp.OutputArguments" BrowseName="0:OutputArguments" ParentNodeId="ns=1;s=Winder.Commands.Clamp" ValueRank="1" ArrayDimensions="0" DataType="Argument">
    <DisplayName>OutputArguments</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.Commands.Clamp</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:ListOfExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>Status</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=6</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>0 done, 1 refused (nothing moved), 2 fault (the machine is in its safe state), 3 aborted (held at a safe point, at rest)</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>Message</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=12</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>the controller's message for a refusal, fault or abort ("" when done)</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>MachineTime</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=11</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>machine time when the command ended [s]</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>EventSequence</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=7</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>sequence number of the last MachineEvent the command emitted</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>SignalSequence</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=7</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>sequence number of the last SignalBlock the command emitted</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>Data</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=12</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>JSON result: the machine snapshot for Checkpoint, else ""</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
      </uax:ListOfExtensionObject>
    </Value>
  </UAVariable>
  <UAMethod NodeId="ns=1;s=Winder.Commands.ClearFaults" BrowseName="1:ClearFaults" ParentNodeId="ns=1;s=Winder.Commands">
    <DisplayName>ClearFaults</DisplayName>
    <Description>clear the faults (and the emergency stop) once the machine is at rest; the axes must be homed again</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.Commands</Reference>
      <Reference ReferenceType="HasProperty">ns=1;s=Winder.Commands.ClearFaults.OutputArguments</Reference>
    </References>
  </UAMethod>
  <UAVariable NodeId="ns=1;s=Winder.Commands.ClearFaults.OutputArguments" BrowseName="0:OutputArguments" ParentNodeId="ns=1;s=Winder.Commands.ClearFaults" ValueRank="1" ArrayDimensions="0" DataType="Argument">
    <DisplayName>OutputArguments</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.Commands.ClearFaults</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:ListOfExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>Status</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=6</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>0 done, 1 refused (nothing moved), 2 fault (the machine is in its safe state), 3 aborted (held at a safe point, at rest)</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>Message</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=12</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>the controller's message for a refusal, fault or abort ("" when done)</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>MachineTime</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=11</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>machine time when the command ended [s]</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>EventSequence</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=7</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>sequence number of the last MachineEvent the command emitted</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>SignalSequence</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=7</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>sequence number of the last SignalBlock the command emitted</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>Data</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=12</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>JSON result: the machine snapshot for Checkpoint, else ""</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
      </uax:ListOfExtensionObject>
    </Value>
  </UAVariable>
  <UAMethod NodeId="ns=1;s=Winder.Commands.Couple" BrowseName="1:Couple" ParentNodeId="ns=1;s=Winder.Commands">
    <DisplayName>Couple</DisplayName>
    <Description>Couple the positioning system to ``unit``, mechanically and electrically.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.Commands</Reference>
      <Reference ReferenceType="HasProperty">ns=1;s=Winder.Commands.Couple.InputArguments</Reference>
      <Reference ReferenceType="HasProperty">ns=1;s=Winder.Commands.Couple.OutputArguments</Reference>
    </References>
  </UAMethod>
  <UAVariable NodeId="ns=1;s=Winder.Commands.Couple.InputArguments" BrowseName="0:InputArguments" ParentNodeId="ns=1;s=Winder.Commands.Couple" ValueRank="1" ArrayDimensions="0" DataType="Argument">
    <DisplayName>InputArguments</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.Commands.Couple</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:ListOfExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>unit</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=12</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>supply unit: A or B</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
      </uax:ListOfExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.Commands.Couple.OutputArguments" BrowseName="0:OutputArguments" ParentNodeId="ns=1;s=Winder.Commands.Couple" ValueRank="1" ArrayDimensions="0" DataType="Argument">
    <DisplayName>OutputArguments</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.Commands.Couple</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:ListOfExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>Status</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=6</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>0 done, 1 refused (nothing moved), 2 fault (the machine is in its safe state), 3 aborted (held at a safe point, at rest)</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>Message</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=12</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>the controller's message for a refusal, fault or abort ("" when done)</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>MachineTime</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=11</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>machine time when the command ended [s]</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>EventSequence</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=7</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>sequence number of the last MachineEvent the command emitted</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>SignalSequence</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=7</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>sequence number of the last SignalBlock the command emitted</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>Data</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=12</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>JSON result: the machine snapshot for Checkpoint, else ""</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
      </uax:ListOfExtensionObject>
    </Value>
  </UAVariable>
  <UAMethod NodeId="ns=1;s=Winder.Commands.Decouple" BrowseName="1:Decouple" ParentNodeId="ns=1;s=Winder.Commands">
    <DisplayName>Decouple</DisplayName>
    <Description>Decouple the positioning system from ``unit`` (it must be clamped).</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.Commands</Reference>
      <Reference ReferenceType="HasProperty">ns=1;s=Winder.Commands.Decouple.InputArguments</Reference>
      <Reference ReferenceType="HasProperty">ns=1;s=Winder.Commands.Decouple.OutputArguments</Reference>
    </References>
  </UAMethod>
  <UAVariable NodeId="ns=1;s=Winder.Commands.Decouple.InputArguments" BrowseName="0:InputArguments" ParentNodeId="ns=1;s=Winder.Commands.Decouple" ValueRank="1" ArrayDimensions="0" DataType="Argument">
    <DisplayName>InputArguments</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.Commands.Decouple</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:ListOfExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>unit</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=12</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>supply unit: A or B</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
      </uax:ListOfExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.Commands.Decouple.OutputArguments" BrowseName="0:OutputArguments" ParentNodeId="ns=1;s=Winder.Commands.Decouple" ValueRank="1" ArrayDimensions="0" DataType="Argument">
    <DisplayName>OutputArguments</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.Commands.Decouple</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:ListOfExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>Status</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=6</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>0 done, 1 refused (nothing moved), 2 fault (the machine is in its safe state), 3 aborted (held at a safe point, at rest)</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>Message</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=12</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>the controller's message for a refusal, fault or abort ("" when done)</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>MachineTime</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=11</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>machine time when the command ended [s]</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>EventSequence</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=7</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>sequence number of the last MachineEvent the command emitted</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>SignalSequence</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=7</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>sequence number of the last SignalBlock the command emitted</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>Data</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=12</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>JSON result: the machine snapshot for Checkpoint, else ""</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
      </uax:ListOfExtensionObject>
    </Value>
  </UAVariable>
  <UAMethod NodeId="ns=1;s=Winder.Commands.Dwell" BrowseName="1:Dwell" ParentNodeId="ns=1;s=Winder.Commands">
    <DisplayName>Dwell</DisplayName>
    <Description>Hold everything as it is for ``time`` [s, &gt;= 0] (a turning shaft keeps turning).</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.Commands</Reference>
      <Reference ReferenceType="HasProperty">ns=1;s=Winder.Commands.Dwell.InputArguments</Reference>
      <Reference ReferenceType="HasProperty">ns=1;s=Winder.Commands.Dwell.OutputArguments</Reference>
    </References>
  </UAMethod>
  <UAVariable NodeId="ns=1;s=Winder.Commands.Dwell.InputArguments" BrowseName="0:InputArguments" ParentNodeId="ns=1;s=Winder.Commands.Dwell" ValueRank="1" ArrayDimensions="0" DataType="Argument">
    <DisplayName>InputArguments</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.Commands.Dwell</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:ListOfExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>time</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=11</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>dwell time [s, &gt;= 0]</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
      </uax:ListOfExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.Commands.Dwell.OutputArguments" BrowseName="0:OutputArguments" ParentNodeId="ns=1;s=Winder.Commands.Dwell" ValueRank="1" ArrayDimensions="0" DataType="Argument">
    <DisplayName>OutputArguments</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.Commands.Dwell</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:ListOfExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>Status</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=6</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>0 done, 1 refused (nothing moved), 2 fault (the machine is in its safe state), 3 aborted (held at a safe point, at rest)</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>Message</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=12</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>the controller's message for a refusal, fault or abort ("" when done)</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>MachineTime</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=11</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>machine time when the command ended [s]</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>EventSequence</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=7</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>sequence number of the last MachineEvent the command emitted</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>SignalSequence</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=7</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>sequence number of the last SignalBlock the command emitted</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>Data</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=12</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>JSON result: the machine snapshot for Checkpoint, else ""</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
      </uax:ListOfExtensionObject>
    </Value>
  </UAVariable>
  <UAMethod NodeId="ns=1;s=Winder.Commands.EmergencyStop" BrowseName="1:EmergencyStop" ParentNodeId="ns=1;s=Winder.Commands">
    <DisplayName>EmergencyStop</DisplayName>
    <Description>stop now, on any session and while a command runs: shaft stopped at its maximum deceleration, both units OFF with their brakes on, the axes disabled; a running command ends with Status 2</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.Commands</Reference>
      <Reference ReferenceType="HasProperty">ns=1;s=Winder.Commands.EmergencyStop.OutputArguments</Reference>
    </References>
  </UAMethod>
  <UAVariable NodeId="ns=1;s=Winder.Commands.EmergencyStop.OutputArguments" BrowseName="0:OutputArguments" ParentNodeId="ns=1;s=Winder.Commands.EmergencyStop" ValueRank="1" ArrayDimensions="0" DataType="Argument">
    <DisplayName>OutputArguments</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.Commands.EmergencyStop</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:ListOfExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>Status</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=6</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>0 done, 1 refused (nothing moved), 2 fault (the machine is in its safe state), 3 aborted (held at a safe point, at rest)</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>Message</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=12</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>the controller's message for a refusal, fault or abort ("" when done)</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>MachineTime</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=11</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>machine time when the command ended [s]</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>EventSequence</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=7</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>sequence number of the last MachineEvent the command emitted</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>SignalSequence</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=7</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>sequence number of the last SignalBlock the command emitted</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>Data</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=12</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>JSON result: the machine snapshot for Checkpoint, else ""</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
      </uax:ListOfExtensionObject>
    </Value>
  </UAVariable>
  <UAMethod NodeId="ns=1;s=Winder.Commands.Home" BrowseName="1:Home" ParentNodeId="ns=1;s=Winder.Commands">
    <DisplayName>Home</DisplayName>
    <Description>Home ``axes``: ``"all"`` (``None`` means all) or one of ``x``, ``y``, ``z``, ``a``,
``b``: drive to the home switches and zero the encoders (no motion before homing).</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.Commands</Reference>
      <Reference ReferenceType="HasProperty">ns=1;s=Winder.Commands.Home.InputArguments</Reference>
      <Reference ReferenceType="HasProperty">ns=1;s=Winder.Commands.Home.OutputArguments</Reference>
    </References>
  </UAMethod>
  <UAVariable NodeId="ns=1;s=Winder.Commands.Home.InputArguments" BrowseName="0:InputArguments" ParentNodeId="ns=1;s=Winder.Commands.Home" ValueRank="1" ArrayDimensions="0" DataType="Argument">
    <DisplayName>InputArguments</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.Commands.Home</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:ListOfExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>axes</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=12</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>optional: the axes to home: all, x, y, z, a or b (absent: all)</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
      </uax:ListOfExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.Commands.Home.OutputArguments" BrowseName="0:OutputArguments" ParentNodeId="ns=1;s=Winder.Commands.Home" ValueRank="1" ArrayDimensions="0" DataType="Argument">
    <DisplayName>OutputArguments</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.Commands.Home</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:ListOfExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>Status</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=6</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>0 done, 1 refused (nothing moved), 2 fault (the machine is in its safe state), 3 aborted (held at a safe point, at rest)</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>Message</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=12</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>the controller's message for a refusal, fault or abort ("" when done)</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>MachineTime</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=11</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>machine time when the command ended [s]</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>EventSequence</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=7</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>sequence number of the last MachineEvent the command emitted</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>SignalSequence</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=7</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>sequence number of the last SignalBlock the command emitted</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>Data</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=12</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>JSON result: the machine snapshot for Checkpoint, else ""</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
      </uax:ListOfExtensionObject>
    </Value>
  </UAVariable>
  <UAMethod NodeId="ns=1;s=Winder.Commands.InjectFault" BrowseName="1:InjectFault" ParentNodeId="ns=1;s=Winder.Commands">
    <DisplayName>InjectFault</DisplayName>
    <Description>Schedule a fault (:data:`fogwind.vocabulary.FAULT_KINDS`) on ``unit`` (unit faults;
None: the paying unit, ``detection_lost``: the riding one) or ``axis``
(``axis_drive_fault``; None: x). It strikes while the machine next advances; the
call then raises :class:`MachineFault` once the machine is safe.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.Commands</Reference>
      <Reference ReferenceType="HasProperty">ns=1;s=Winder.Commands.InjectFault.InputArguments</Reference>
      <Reference ReferenceType="HasProperty">ns=1;s=Winder.Commands.InjectFault.OutputArguments</Reference>
    </References>
  </UAMethod>
  <UAVariable NodeId="ns=1;s=Winder.Commands.InjectFault.InputArguments" BrowseName="0:InputArguments" ParentNodeId="ns=1;s=Winder.Commands.InjectFault" ValueRank="1" ArrayDimensions="0" DataType="Argument">
    <DisplayName>InputArguments</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.Commands.InjectFault</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:ListOfExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>kind</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=12</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>fault kind (fiber_break, emergency_stop, axis_drive_fault, ...: fogwind.vocabulary.FAULT_KINDS)</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>unit</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=12</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>optional: unit the fault strikes: A or B (absent: the paying unit; detection_lost: the riding one)</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>axis</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=12</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>optional: axis the fault strikes: x, y, z, a or b (absent: x)</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
      </uax:ListOfExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.Commands.InjectFault.OutputArguments" BrowseName="0:OutputArguments" ParentNodeId="ns=1;s=Winder.Commands.InjectFault" ValueRank="1" ArrayDimensions="0" DataType="Argument">
    <DisplayName>OutputArguments</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.Commands.InjectFault</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:ListOfExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>Status</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=6</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>0 done, 1 refused (nothing moved), 2 fault (the machine is in its safe state), 3 aborted (held at a safe point, at rest)</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>Message</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=12</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>the controller's message for a refusal, fault or abort ("" when done)</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>MachineTime</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=11</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>machine time when the command ended [s]</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>EventSequence</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=7</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>sequence number of the last MachineEvent the command emitted</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>SignalSequence</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=7</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>sequence number of the last SignalBlock the command emitted</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>Data</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=12</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>JSON result: the machine snapshot for Checkpoint, else ""</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
      </uax:ListOfExtensionObject>
    </Value>
  </UAVariable>
  <UAMethod NodeId="ns=1;s=Winder.Commands.Move" BrowseName="1:Move" ParentNodeId="ns=1;s=Winder.Commands">
    <DisplayName>Move</DisplayName>
    <Description>Coordinated absolute move of the named axes: ``x``, ``y``, ``z`` [m], ``a``, ``b``
[rad] (signs: module docstring); ``None`` leaves an axis where it is.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.Commands</Reference>
      <Reference ReferenceType="HasProperty">ns=1;s=Winder.Commands.Move.InputArguments</Reference>
      <Reference ReferenceType="HasProperty">ns=1;s=Winder.Commands.Move.OutputArguments</Reference>
    </References>
  </UAMethod>
  <UAVariable NodeId="ns=1;s=Winder.Commands.Move.InputArguments" BrowseName="0:InputArguments" ParentNodeId="ns=1;s=Winder.Commands.Move" ValueRank="1" ArrayDimensions="0" DataType="Argument">
    <DisplayName>InputArguments</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.Commands.Move</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:ListOfExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>x</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=11</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>optional: x target [m from the product spool's mid-plane, along the shaft] (absent: x stays)</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>y</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=11</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>optional: y target [m] (absent: y stays)</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>z</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=11</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>optional: z target [m] (absent: z stays)</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>a</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=11</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>optional: a target [rad, round the shaft from +y towards +z] (absent: a stays)</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>b</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=11</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>optional: b target [rad, tilt about z] (absent: b stays)</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
      </uax:ListOfExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.Commands.Move.OutputArguments" BrowseName="0:OutputArguments" ParentNodeId="ns=1;s=Winder.Commands.Move" ValueRank="1" ArrayDimensions="0" DataType="Argument">
    <DisplayName>OutputArguments</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.Commands.Move</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:ListOfExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>Status</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=6</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>0 done, 1 refused (nothing moved), 2 fault (the machine is in its safe state), 3 aborted (held at a safe point, at rest)</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>Message</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=12</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>the controller's message for a refusal, fault or abort ("" when done)</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>MachineTime</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=11</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>machine time when the command ended [s]</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>EventSequence</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=7</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>sequence number of the last MachineEvent the command emitted</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>SignalSequence</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=7</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>sequence number of the last SignalBlock the command emitted</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>Data</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=12</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>JSON result: the machine snapshot for Checkpoint, else ""</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
      </uax:ListOfExtensionObject>
    </Value>
  </UAVariable>
  <UAMethod NodeId="ns=1;s=Winder.Commands.Position" BrowseName="1:Position" ParentNodeId="ns=1;s=Winder.Commands">
    <DisplayName>Position</DisplayName>
    <Description>Carry (or reach) supply unit ``unit`` (``"A"``/``"B"``) to ``pose``: ``"payout"``
(its guide wheel at the product spool) or ``"ride"`` (at its ride clamp, at the
present clamping height), round the shaft on a checked path.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.Commands</Reference>
      <Reference ReferenceType="HasProperty">ns=1;s=Winder.Commands.Position.InputArguments</Reference>
      <Reference ReferenceType="HasProperty">ns=1;s=Winder.Commands.Position.OutputArguments</Reference>
    </References>
  </UAMethod>
  <UAVariable NodeId="ns=1;s=Winder.Commands.Position.InputArguments" BrowseName="0:InputArguments" ParentNodeId="ns=1;s=Winder.Commands.Position" ValueRank="1" ArrayDimensions="0" DataType="Argument">
    <DisplayName>InputArguments</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.Commands.Position</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:ListOfExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>unit</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=12</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>supply unit: A or B</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>pose</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=12</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>payout (guide wheel at the product spool) or ride (at its ride clamp)</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
      </uax:ListOfExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.Commands.Position.OutputArguments" BrowseName="0:OutputArguments" ParentNodeId="ns=1;s=Winder.Commands.Position" ValueRank="1" ArrayDimensions="0" DataType="Argument">
    <DisplayName>OutputArguments</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.Commands.Position</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:ListOfExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>Status</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=6</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>0 done, 1 refused (nothing moved), 2 fault (the machine is in its safe state), 3 aborted (held at a safe point, at rest)</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>Message</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=12</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>the controller's message for a refusal, fault or abort ("" when done)</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>MachineTime</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=11</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>machine time when the command ended [s]</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>EventSequence</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=7</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>sequence number of the last MachineEvent the command emitted</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>SignalSequence</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=7</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>sequence number of the last SignalBlock the command emitted</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>Data</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=12</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>JSON result: the machine snapshot for Checkpoint, else ""</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
      </uax:ListOfExtensionObject>
    </Value>
  </UAVariable>
  <UAMethod NodeId="ns=1;s=Winder.Commands.PowerOn" BrowseName="1:PowerOn" ParentNodeId="ns=1;s=Winder.Commands">
    <DisplayName>PowerOn</DisplayName>
    <Description>the machine's DIO start-up (a fresh run, before its first command)</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.Commands</Reference>
      <Reference ReferenceType="HasProperty">ns=1;s=Winder.Commands.PowerOn.OutputArguments</Reference>
    </References>
  </UAMethod>
  <UAVariable NodeId="ns=1;s=Winder.Commands.PowerOn.OutputArguments" BrowseName="0:OutputArguments" ParentNodeId="ns=1;s=Winder.Commands.PowerOn" ValueRank="1" ArrayDimensions="0" DataType="Argument">
    <DisplayName>OutputArguments</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.Commands.PowerOn</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:ListOfExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>Status</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=6</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>0 done, 1 refused (nothing moved), 2 fault (the machine is in its safe state), 3 aborted (held at a safe point, at rest)</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>Message</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=12</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>the controller's message for a refusal, fault or abort ("" when done)</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>MachineTime</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=11</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>machine time when the command ended [s]</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>EventSequence</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=7</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>sequence number of the last MachineEvent the command emitted</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>SignalSequence</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=7</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>sequence number of the last SignalBlock the command emitted</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>Data</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=12</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>JSON result: the machine snapshot for Checkpoint, else ""</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
      </uax:ListOfExtensionObject>
    </Value>
  </UAVariable>
  <UAMethod NodeId="ns=1;s=Winder.Commands.RequestHold" BrowseName="1:RequestHold" ParentNodeId="ns=1;s=Winder.Commands">
    <DisplayName>RequestHold</DisplayName>
    <Description>hold a running wind at the next safe point: the controller emits a `held` MachineEvent (Details: turns, turns_wound, turns_left), sets Held and waits for ResumeHold; call it on a second session: the first one is waiting for the wind</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.Commands</Reference>
      <Reference ReferenceType="HasProperty">ns=1;s=Winder.Commands.RequestHold.OutputArguments</Reference>
    </References>
  </UAMethod>
  <UAVariable NodeId="ns=1;s=Winder.Commands.RequestHold.OutputArguments" BrowseName="0:OutputArguments" ParentNodeId="ns=1;s=Winder.Commands.RequestHold" ValueRank="1" ArrayDimensions="0" DataType="Argument">
    <DisplayName>OutputArguments</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.Commands.RequestHold</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:ListOfExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>Status</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=6</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>0 done, 1 refused (nothing moved), 2 fault (the machine is in its safe state), 3 aborted (held at a safe point, at rest)</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>Message</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=12</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>the controller's message for a refusal, fault or abort ("" when done)</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>MachineTime</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=11</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>machine time when the command ended [s]</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>EventSequence</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=7</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>sequence number of the last MachineEvent the command emitted</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>SignalSequence</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=7</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>sequence number of the last SignalBlock the command emitted</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>Data</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=12</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>JSON result: the machine snapshot for Checkpoint, else ""</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
      </uax:ListOfExtensionObject>
    </Value>
  </UAVariable>
  <UAMethod NodeId="ns=1;s=Winder.Commands.Restore" BrowseName="1:Restore" ParentNodeId="ns=1;s=Winder.Commands">
    <DisplayName>Restore</DisplayName>
    <Description>put the machine back into a checkpointed state (a resumed run)</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.Commands</Reference>
      <Reference ReferenceType="HasProperty">ns=1;s=Winder.Commands.Restore.InputArguments</Reference>
      <Reference ReferenceType="HasProperty">ns=1;s=Winder.Commands.Restore.OutputArguments</Reference>
    </References>
  </UAMethod>
  <UAVariable NodeId="ns=1;s=Winder.Commands.Restore.InputArguments" BrowseName="0:InputArguments" ParentNodeId="ns=1;s=Winder.Commands.Restore" ValueRank="1" ArrayDimensions="0" DataType="Argument">
    <DisplayName>InputArguments</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.Commands.Restore</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:ListOfExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>Snapshot</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=12</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>JSON snapshot a Checkpoint returned</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
      </uax:ListOfExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.Commands.Restore.OutputArguments" BrowseName="0:OutputArguments" ParentNodeId="ns=1;s=Winder.Commands.Restore" ValueRank="1" ArrayDimensions="0" DataType="Argument">
    <DisplayName>OutputArguments</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.Commands.Restore</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:ListOfExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>Status</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=6</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>0 done, 1 refused (nothing moved), 2 fault (the machine is in its safe state), 3 aborted (held at a safe point, at rest)</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>Message</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=12</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>the controller's message for a refusal, fault or abort ("" when done)</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>MachineTime</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=11</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>machine time when the command ended [s]</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>EventSequence</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=7</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>sequence number of the last MachineEvent the command emitted</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>SignalSequence</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=7</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>sequence number of the last SignalBlock the command emitted</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>Data</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=12</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>JSON result: the machine snapshot for Checkpoint, else ""</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
      </uax:ListOfExtensionObject>
    </Value>
  </UAVariable>
  <UAMethod NodeId="ns=1;s=Winder.Commands.ResumeHold" BrowseName="1:ResumeHold" ParentNodeId="ns=1;s=Winder.Commands">
    <DisplayName>ResumeHold</DisplayName>
    <Description>answer a held wind (refused when nothing is held); a host that is lost answers false (the watchdog)</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.Commands</Reference>
      <Reference ReferenceType="HasProperty">ns=1;s=Winder.Commands.ResumeHold.InputArguments</Reference>
      <Reference ReferenceType="HasProperty">ns=1;s=Winder.Commands.ResumeHold.OutputArguments</Reference>
    </References>
  </UAMethod>
  <UAVariable NodeId="ns=1;s=Winder.Commands.ResumeHold.InputArguments" BrowseName="0:InputArguments" ParentNodeId="ns=1;s=Winder.Commands.ResumeHold" ValueRank="1" ArrayDimensions="0" DataType="Argument">
    <DisplayName>InputArguments</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.Commands.ResumeHold</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:ListOfExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>Proceed</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=1</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>true: wind the turns left; false: abort the wind (it then ends with Status 3, at rest)</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
      </uax:ListOfExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.Commands.ResumeHold.OutputArguments" BrowseName="0:OutputArguments" ParentNodeId="ns=1;s=Winder.Commands.ResumeHold" ValueRank="1" ArrayDimensions="0" DataType="Argument">
    <DisplayName>OutputArguments</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.Commands.ResumeHold</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:ListOfExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>Status</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=6</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>0 done, 1 refused (nothing moved), 2 fault (the machine is in its safe state), 3 aborted (held at a safe point, at rest)</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>Message</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=12</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>the controller's message for a refusal, fault or abort ("" when done)</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>MachineTime</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=11</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>machine time when the command ended [s]</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>EventSequence</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=7</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>sequence number of the last MachineEvent the command emitted</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>SignalSequence</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=7</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>sequence number of the last SignalBlock the command emitted</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>Data</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=12</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>JSON result: the machine snapshot for Checkpoint, else ""</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
      </uax:ListOfExtensionObject>
    </Value>
  </UAVariable>
  <UAMethod NodeId="ns=1;s=Winder.Commands.SafeStop" BrowseName="1:SafeStop" ParentNodeId="ns=1;s=Winder.Commands">
    <DisplayName>SafeStop</DisplayName>
    <Description>Abort: stop the shaft under control, both units OFF with their bias, brakes on,
axes still. ``reason``: what the operator or the interpreter gave.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.Commands</Reference>
      <Reference ReferenceType="HasProperty">ns=1;s=Winder.Commands.SafeStop.InputArguments</Reference>
      <Reference ReferenceType="HasProperty">ns=1;s=Winder.Commands.SafeStop.OutputArguments</Reference>
    </References>
  </UAMethod>
  <UAVariable NodeId="ns=1;s=Winder.Commands.SafeStop.InputArguments" BrowseName="0:InputArguments" ParentNodeId="ns=1;s=Winder.Commands.SafeStop" ValueRank="1" ArrayDimensions="0" DataType="Argument">
    <DisplayName>InputArguments</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.Commands.SafeStop</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:ListOfExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>reason</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=12</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>why the run is stopped (the operator's or the interpreter's words)</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
      </uax:ListOfExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.Commands.SafeStop.OutputArguments" BrowseName="0:OutputArguments" ParentNodeId="ns=1;s=Winder.Commands.SafeStop" ValueRank="1" ArrayDimensions="0" DataType="Argument">
    <DisplayName>OutputArguments</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.Commands.SafeStop</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:ListOfExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>Status</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=6</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>0 done, 1 refused (nothing moved), 2 fault (the machine is in its safe state), 3 aborted (held at a safe point, at rest)</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>Message</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=12</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>the controller's message for a refusal, fault or abort ("" when done)</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>MachineTime</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=11</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>machine time when the command ended [s]</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>EventSequence</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=7</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>sequence number of the last MachineEvent the command emitted</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>SignalSequence</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=7</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>sequence number of the last SignalBlock the command emitted</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>Data</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=12</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>JSON result: the machine snapshot for Checkpoint, else ""</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
      </uax:ListOfExtensionObject>
    </Value>
  </UAVariable>
  <UAMethod NodeId="ns=1;s=Winder.Commands.SetAcceleration" BrowseName="1:SetAcceleration" ParentNodeId="ns=1;s=Winder.Commands">
    <DisplayName>SetAcceleration</DisplayName>
    <Description>Main-shaft acceleration (and deceleration) limit [rad/s^2, &gt; 0].</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.Commands</Reference>
      <Reference ReferenceType="HasProperty">ns=1;s=Winder.Commands.SetAcceleration.InputArguments</Reference>
      <Reference ReferenceType="HasProperty">ns=1;s=Winder.Commands.SetAcceleration.OutputArguments</Reference>
    </References>
  </UAMethod>
  <UAVariable NodeId="ns=1;s=Winder.Commands.SetAcceleration.InputArguments" BrowseName="0:InputArguments" ParentNodeId="ns=1;s=Winder.Commands.SetAcceleration" ValueRank="1" ArrayDimensions="0" DataType="Argument">
    <DisplayName>InputArguments</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.Commands.SetAcceleration</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:ListOfExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>value</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=11</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>main-shaft acceleration and deceleration limit [rad/s^2, &gt; 0]</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
      </uax:ListOfExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.Commands.SetAcceleration.OutputArguments" BrowseName="0:OutputArguments" ParentNodeId="ns=1;s=Winder.Commands.SetAcceleration" ValueRank="1" ArrayDimensions="0" DataType="Argument">
    <DisplayName>OutputArguments</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.Commands.SetAcceleration</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:ListOfExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>Status</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=6</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>0 done, 1 refused (nothing moved), 2 fault (the machine is in its safe state), 3 aborted (held at a safe point, at rest)</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>Message</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=12</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>the controller's message for a refusal, fault or abort ("" when done)</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>MachineTime</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=11</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>machine time when the command ended [s]</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>EventSequence</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=7</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>sequence number of the last MachineEvent the command emitted</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>SignalSequence</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=7</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>sequence number of the last SignalBlock the command emitted</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>Data</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=12</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>JSON result: the machine snapshot for Checkpoint, else ""</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
      </uax:ListOfExtensionObject>
    </Value>
  </UAVariable>
  <UAMethod NodeId="ns=1;s=Winder.Commands.SetBrake" BrowseName="1:SetBrake" ParentNodeId="ns=1;s=Winder.Commands">
    <DisplayName>SetBrake</DisplayName>
    <Description>Engage (True) or release (False) the supply-spool brake of ``unit``.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.Commands</Reference>
      <Reference ReferenceType="HasProperty">ns=1;s=Winder.Commands.SetBrake.InputArguments</Reference>
      <Reference ReferenceType="HasProperty">ns=1;s=Winder.Commands.SetBrake.OutputArguments</Reference>
    </References>
  </UAMethod>
  <UAVariable NodeId="ns=1;s=Winder.Commands.SetBrake.InputArguments" BrowseName="0:InputArguments" ParentNodeId="ns=1;s=Winder.Commands.SetBrake" ValueRank="1" ArrayDimensions="0" DataType="Argument">
    <DisplayName>InputArguments</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.Commands.SetBrake</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:ListOfExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>unit</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=12</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>supply unit: A or B</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>engaged</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=1</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>true: brake engaged, false: released</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
      </uax:ListOfExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.Commands.SetBrake.OutputArguments" BrowseName="0:OutputArguments" ParentNodeId="ns=1;s=Winder.Commands.SetBrake" ValueRank="1" ArrayDimensions="0" DataType="Argument">
    <DisplayName>OutputArguments</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.Commands.SetBrake</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:ListOfExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>Status</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=6</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>0 done, 1 refused (nothing moved), 2 fault (the machine is in its safe state), 3 aborted (held at a safe point, at rest)</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>Message</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=12</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>the controller's message for a refusal, fault or abort ("" when done)</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>MachineTime</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=11</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>machine time when the command ended [s]</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>EventSequence</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=7</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>sequence number of the last MachineEvent the command emitted</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>SignalSequence</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=7</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>sequence number of the last SignalBlock the command emitted</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>Data</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=12</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>JSON result: the machine snapshot for Checkpoint, else ""</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
      </uax:ListOfExtensionObject>
    </Value>
  </UAVariable>
  <UAMethod NodeId="ns=1;s=Winder.Commands.SetController" BrowseName="1:SetController" ParentNodeId="ns=1;s=Winder.Commands">
    <DisplayName>SetController</DisplayName>
    <Description>Run controller set ``name`` on ``unit`` from now on (the unit model's
``[controllers.NAME]``, or ``thesis_pid``: its base ``[controller]``), its tension and
dancer position kept. Refused (:class:`MachineRefusal`) while ``unit`` is ACTIVE.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.Commands</Reference>
      <Reference ReferenceType="HasProperty">ns=1;s=Winder.Commands.SetController.InputArguments</Reference>
      <Reference ReferenceType="HasProperty">ns=1;s=Winder.Commands.SetController.OutputArguments</Reference>
    </References>
  </UAMethod>
  <UAVariable NodeId="ns=1;s=Winder.Commands.SetController.InputArguments" BrowseName="0:InputArguments" ParentNodeId="ns=1;s=Winder.Commands.SetController" ValueRank="1" ArrayDimensions="0" DataType="Argument">
    <DisplayName>InputArguments</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.Commands.SetController</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:ListOfExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>unit</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=12</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>supply unit: A or B</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>name</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=12</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>controller set of the unit model ([controllers.NAME], or thesis_pid)</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
      </uax:ListOfExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.Commands.SetController.OutputArguments" BrowseName="0:OutputArguments" ParentNodeId="ns=1;s=Winder.Commands.SetController" ValueRank="1" ArrayDimensions="0" DataType="Argument">
    <DisplayName>OutputArguments</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.Commands.SetController</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:ListOfExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>Status</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=6</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>0 done, 1 refused (nothing moved), 2 fault (the machine is in its safe state), 3 aborted (held at a safe point, at rest)</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>Message</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=12</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>the controller's message for a refusal, fault or abort ("" when done)</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>MachineTime</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=11</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>machine time when the command ended [s]</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>EventSequence</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=7</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>sequence number of the last MachineEvent the command emitted</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>SignalSequence</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=7</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>sequence number of the last SignalBlock the command emitted</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>Data</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=12</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>JSON result: the machine snapshot for Checkpoint, else ""</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
      </uax:ListOfExtensionObject>
    </Value>
  </UAVariable>
  <UAMethod NodeId="ns=1;s=Winder.Commands.SetFeedforward" BrowseName="1:SetFeedforward" ParentNodeId="ns=1;s=Winder.Commands">
    <DisplayName>SetFeedforward</DisplayName>
    <Description>Switch the tension feedforward of ``unit`` on (True) or off (False): loop 1 adds the
fiber-acceleration term its controller set's ``feedforward.source`` names.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.Commands</Reference>
      <Reference ReferenceType="HasProperty">ns=1;s=Winder.Commands.SetFeedforward.InputArguments</Reference>
      <Reference ReferenceType="HasProperty">ns=1;s=Winder.Commands.SetFeedforward.OutputArguments</Reference>
    </References>
  </UAMethod>
  <UAVariable NodeId="ns=1;s=Winder.Commands.SetFeedforward.InputArguments" BrowseName="0:InputArguments" ParentNodeId="ns=1;s=Winder.Commands.SetFeedforward" ValueRank="1" ArrayDimensions="0" DataType="Argument">
    <DisplayName>InputArguments</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.Commands.SetFeedforward</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:ListOfExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>unit</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=12</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>supply unit: A or B</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>on</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=1</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>true: tension feedforward on, false: off</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
      </uax:ListOfExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.Commands.SetFeedforward.OutputArguments" BrowseName="0:OutputArguments" ParentNodeId="ns=1;s=Winder.Commands.SetFeedforward" ValueRank="1" ArrayDimensions="0" DataType="Argument">
    <DisplayName>OutputArguments</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.Commands.SetFeedforward</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:ListOfExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>Status</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=6</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>0 done, 1 refused (nothing moved), 2 fault (the machine is in its safe state), 3 aborted (held at a safe point, at rest)</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>Message</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=12</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>the controller's message for a refusal, fault or abort ("" when done)</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>MachineTime</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=11</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>machine time when the command ended [s]</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>EventSequence</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=7</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>sequence number of the last MachineEvent the command emitted</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>SignalSequence</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=7</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>sequence number of the last SignalBlock the command emitted</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>Data</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=12</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>JSON result: the machine snapshot for Checkpoint, else ""</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
      </uax:ListOfExtensionObject>
    </Value>
  </UAVariable>
  <UAMethod NodeId="ns=1;s=Winder.Commands.SetGains" BrowseName="1:SetGains" ParentNodeId="ns=1;s=Winder.Commands">
    <DisplayName>SetGains</DisplayName>
    <Description>Loop-2 PID gains of ``unit`` (load-cell tension [N] -&gt; dancer force [N]: ``kp``
dimensionless, ``ki`` [1/s], ``kd`` [s]; all &gt;= 0; None keeps the value in force).</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.Commands</Reference>
      <Reference ReferenceType="HasProperty">ns=1;s=Winder.Commands.SetGains.InputArguments</Reference>
      <Reference ReferenceType="HasProperty">ns=1;s=Winder.Commands.SetGains.OutputArguments</Reference>
    </References>
  </UAMethod>
  <UAVariable NodeId="ns=1;s=Winder.Commands.SetGains.InputArguments" BrowseName="0:InputArguments" ParentNodeId="ns=1;s=Winder.Commands.SetGains" ValueRank="1" ArrayDimensions="0" DataType="Argument">
    <DisplayName>InputArguments</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.Commands.SetGains</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:ListOfExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>unit</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=12</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>supply unit: A or B</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>kp</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=11</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>loop-2 proportional gain (load-cell tension [N] -&gt; dancer force [N]; dimensionless, &gt;= 0)</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>ki</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=11</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>optional: loop-2 integral gain [1/s, &gt;= 0] (absent: kept)</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>kd</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=11</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>optional: loop-2 derivative gain [s, &gt;= 0] (absent: kept)</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
      </uax:ListOfExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.Commands.SetGains.OutputArguments" BrowseName="0:OutputArguments" ParentNodeId="ns=1;s=Winder.Commands.SetGains" ValueRank="1" ArrayDimensions="0" DataType="Argument">
    <DisplayName>OutputArguments</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.Commands.SetGains</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:ListOfExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>Status</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=6</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>0 done, 1 refused (nothing moved), 2 fault (the machine is in its safe state), 3 aborted (held at a safe point, at rest)</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>Message</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=12</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>the controller's message for a refusal, fault or abort ("" when done)</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>MachineTime</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=11</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>machine time when the command ended [s]</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>EventSequence</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=7</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>sequence number of the last MachineEvent the command emitted</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>SignalSequence</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=7</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>sequence number of the last SignalBlock the command emitted</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>Data</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=12</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>JSON result: the machine snapshot for Checkpoint, else ""</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
      </uax:ListOfExtensionObject>
    </Value>
  </UAVariable>
  <UAMethod NodeId="ns=1;s=Winder.Commands.SetJogZone" BrowseName="1:SetJogZone" ParentNodeId="ns=1;s=Winder.Commands">
    <DisplayName>SetJogZone</DisplayName>
    <Description>Width of the jog zone [rad], from shaft angle 0 in the winding sense.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.Commands</Reference>
      <Reference ReferenceType="HasProperty">ns=1;s=Winder.Commands.SetJogZone.InputArguments</Reference>
      <Reference ReferenceType="HasProperty">ns=1;s=Winder.Commands.SetJogZone.OutputArguments</Reference>
    </References>
  </UAMethod>
  <UAVariable NodeId="ns=1;s=Winder.Commands.SetJogZone.InputArguments" BrowseName="0:InputArguments" ParentNodeId="ns=1;s=Winder.Commands.SetJogZone" ValueRank="1" ArrayDimensions="0" DataType="Argument">
    <DisplayName>InputArguments</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.Commands.SetJogZone</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:ListOfExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>angle</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=11</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>width of the jog zone [rad, from shaft angle 0 in the winding sense]</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
      </uax:ListOfExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.Commands.SetJogZone.OutputArguments" BrowseName="0:OutputArguments" ParentNodeId="ns=1;s=Winder.Commands.SetJogZone" ValueRank="1" ArrayDimensions="0" DataType="Argument">
    <DisplayName>OutputArguments</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.Commands.SetJogZone</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:ListOfExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>Status</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=6</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>0 done, 1 refused (nothing moved), 2 fault (the machine is in its safe state), 3 aborted (held at a safe point, at rest)</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>Message</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=12</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>the controller's message for a refusal, fault or abort ("" when done)</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>MachineTime</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=11</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>machine time when the command ended [s]</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>EventSequence</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=7</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>sequence number of the last MachineEvent the command emitted</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>SignalSequence</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=7</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>sequence number of the last SignalBlock the command emitted</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>Data</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=12</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>JSON result: the machine snapshot for Checkpoint, else ""</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
      </uax:ListOfExtensionObject>
    </Value>
  </UAVariable>
  <UAMethod NodeId="ns=1;s=Winder.Commands.SetSlowZoneSpeed" BrowseName="1:SetSlowZoneSpeed" ParentNodeId="ns=1;s=Winder.Commands">
    <DisplayName>SetSlowZoneSpeed</DisplayName>
    <Description>Main-shaft speed inside the jog zone [rad/s, &gt; 0]; a zone slower than the winding
speed is slowed through, once per revolution.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.Commands</Reference>
      <Reference ReferenceType="HasProperty">ns=1;s=Winder.Commands.SetSlowZoneSpeed.InputArguments</Reference>
      <Reference ReferenceType="HasProperty">ns=1;s=Winder.Commands.SetSlowZoneSpeed.OutputArguments</Reference>
    </References>
  </UAMethod>
  <UAVariable NodeId="ns=1;s=Winder.Commands.SetSlowZoneSpeed.InputArguments" BrowseName="0:InputArguments" ParentNodeId="ns=1;s=Winder.Commands.SetSlowZoneSpeed" ValueRank="1" ArrayDimensions="0" DataType="Argument">
    <DisplayName>InputArguments</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.Commands.SetSlowZoneSpeed</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:ListOfExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>value</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=11</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>main-shaft speed inside the jog zone [rad/s, &gt; 0]</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
      </uax:ListOfExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.Commands.SetSlowZoneSpeed.OutputArguments" BrowseName="0:OutputArguments" ParentNodeId="ns=1;s=Winder.Commands.SetSlowZoneSpeed" ValueRank="1" ArrayDimensions="0" DataType="Argument">
    <DisplayName>OutputArguments</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.Commands.SetSlowZoneSpeed</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:ListOfExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>Status</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=6</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>0 done, 1 refused (nothing moved), 2 fault (the machine is in its safe state), 3 aborted (held at a safe point, at rest)</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>Message</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=12</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>the controller's message for a refusal, fault or abort ("" when done)</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>MachineTime</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=11</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>machine time when the command ended [s]</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>EventSequence</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=7</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>sequence number of the last MachineEvent the command emitted</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>SignalSequence</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=7</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>sequence number of the last SignalBlock the command emitted</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>Data</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=12</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>JSON result: the machine snapshot for Checkpoint, else ""</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
      </uax:ListOfExtensionObject>
    </Value>
  </UAVariable>
  <UAMethod NodeId="ns=1;s=Winder.Commands.SetSpool" BrowseName="1:SetSpool" ParentNodeId="ns=1;s=Winder.Commands">
    <DisplayName>SetSpool</DisplayName>
    <Description>Mount the coil's product spool: winding-surface (hub) radius, flange height above
it and winding width between the flanges [m] (None: the machine spool's). The spool
is centred on x = 0.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.Commands</Reference>
      <Reference ReferenceType="HasProperty">ns=1;s=Winder.Commands.SetSpool.InputArguments</Reference>
      <Reference ReferenceType="HasProperty">ns=1;s=Winder.Commands.SetSpool.OutputArguments</Reference>
    </References>
  </UAMethod>
  <UAVariable NodeId="ns=1;s=Winder.Commands.SetSpool.InputArguments" BrowseName="0:InputArguments" ParentNodeId="ns=1;s=Winder.Commands.SetSpool" ValueRank="1" ArrayDimensions="0" DataType="Argument">
    <DisplayName>InputArguments</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.Commands.SetSpool</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:ListOfExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>radius</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=11</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>product spool's hub (winding-surface) radius [m]</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>flange</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=11</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>optional: flange height above the hub [m] (absent: the machine spool's)</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>width</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=11</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>optional: winding width between the flanges [m] (absent: the machine spool's)</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
      </uax:ListOfExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.Commands.SetSpool.OutputArguments" BrowseName="0:OutputArguments" ParentNodeId="ns=1;s=Winder.Commands.SetSpool" ValueRank="1" ArrayDimensions="0" DataType="Argument">
    <DisplayName>OutputArguments</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.Commands.SetSpool</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:ListOfExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>Status</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=6</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>0 done, 1 refused (nothing moved), 2 fault (the machine is in its safe state), 3 aborted (held at a safe point, at rest)</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>Message</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=12</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>the controller's message for a refusal, fault or abort ("" when done)</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>MachineTime</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=11</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>machine time when the command ended [s]</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>EventSequence</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=7</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>sequence number of the last MachineEvent the command emitted</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>SignalSequence</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=7</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>sequence number of the last SignalBlock the command emitted</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>Data</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=12</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>JSON result: the machine snapshot for Checkpoint, else ""</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
      </uax:ListOfExtensionObject>
    </Value>
  </UAVariable>
  <UAMethod NodeId="ns=1;s=Winder.Commands.SetTensionSetpoint" BrowseName="1:SetTensionSetpoint" ParentNodeId="ns=1;s=Winder.Commands">
    <DisplayName>SetTensionSetpoint</DisplayName>
    <Description>Fiber tension set point of ``unit`` in ACTIVE [N, a pull].</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.Commands</Reference>
      <Reference ReferenceType="HasProperty">ns=1;s=Winder.Commands.SetTensionSetpoint.InputArguments</Reference>
      <Reference ReferenceType="HasProperty">ns=1;s=Winder.Commands.SetTensionSetpoint.OutputArguments</Reference>
    </References>
  </UAMethod>
  <UAVariable NodeId="ns=1;s=Winder.Commands.SetTensionSetpoint.InputArguments" BrowseName="0:InputArguments" ParentNodeId="ns=1;s=Winder.Commands.SetTensionSetpoint" ValueRank="1" ArrayDimensions="0" DataType="Argument">
    <DisplayName>InputArguments</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.Commands.SetTensionSetpoint</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:ListOfExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>unit</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=12</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>supply unit: A or B</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>value</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=11</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>fiber tension set point in ACTIVE [N, a pull]</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
      </uax:ListOfExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.Commands.SetTensionSetpoint.OutputArguments" BrowseName="0:OutputArguments" ParentNodeId="ns=1;s=Winder.Commands.SetTensionSetpoint" ValueRank="1" ArrayDimensions="0" DataType="Argument">
    <DisplayName>OutputArguments</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.Commands.SetTensionSetpoint</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:ListOfExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>Status</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=6</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>0 done, 1 refused (nothing moved), 2 fault (the machine is in its safe state), 3 aborted (held at a safe point, at rest)</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>Message</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=12</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>the controller's message for a refusal, fault or abort ("" when done)</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>MachineTime</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=11</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>machine time when the command ended [s]</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>EventSequence</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=7</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>sequence number of the last MachineEvent the command emitted</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>SignalSequence</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=7</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>sequence number of the last SignalBlock the command emitted</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>Data</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=12</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>JSON result: the machine snapshot for Checkpoint, else ""</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
      </uax:ListOfExtensionObject>
    </Value>
  </UAVariable>
  <UAMethod NodeId="ns=1;s=Winder.Commands.SetTensionState" BrowseName="1:SetTensionState" ParentNodeId="ns=1;s=Winder.Commands">
    <DisplayName>SetTensionState</DisplayName>
    <Description>Tension-control state of ``unit``: ``OFF``, ``PASSIVE``, ``ACTIVE``, ``RIDE``,
``RIDE_PREP``, ``RIDE_ACTIVE`` (:class:`fogwind.vocabulary.TensionState`; transitions
out of order are refused, :mod:`fogwind.machine.tension_states`).</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.Commands</Reference>
      <Reference ReferenceType="HasProperty">ns=1;s=Winder.Commands.SetTensionState.InputArguments</Reference>
      <Reference ReferenceType="HasProperty">ns=1;s=Winder.Commands.SetTensionState.OutputArguments</Reference>
    </References>
  </UAMethod>
  <UAVariable NodeId="ns=1;s=Winder.Commands.SetTensionState.InputArguments" BrowseName="0:InputArguments" ParentNodeId="ns=1;s=Winder.Commands.SetTensionState" ValueRank="1" ArrayDimensions="0" DataType="Argument">
    <DisplayName>InputArguments</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.Commands.SetTensionState</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:ListOfExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>unit</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=12</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>supply unit: A or B</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>state</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=12</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>tension-control state: OFF, PASSIVE, ACTIVE, RIDE, RIDE_PREP or RIDE_ACTIVE</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
      </uax:ListOfExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.Commands.SetTensionState.OutputArguments" BrowseName="0:OutputArguments" ParentNodeId="ns=1;s=Winder.Commands.SetTensionState" ValueRank="1" ArrayDimensions="0" DataType="Argument">
    <DisplayName>OutputArguments</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.Commands.SetTensionState</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:ListOfExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>Status</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=6</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>0 done, 1 refused (nothing moved), 2 fault (the machine is in its safe state), 3 aborted (held at a safe point, at rest)</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>Message</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=12</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>the controller's message for a refusal, fault or abort ("" when done)</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>MachineTime</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=11</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>machine time when the command ended [s]</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>EventSequence</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=7</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>sequence number of the last MachineEvent the command emitted</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>SignalSequence</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=7</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>sequence number of the last SignalBlock the command emitted</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>Data</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=12</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>JSON result: the machine snapshot for Checkpoint, else ""</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
      </uax:ListOfExtensionObject>
    </Value>
  </UAVariable>
  <UAMethod NodeId="ns=1;s=Winder.Commands.SetWindingSpeed" BrowseName="1:SetWindingSpeed" ParentNodeId="ns=1;s=Winder.Commands">
    <DisplayName>SetWindingSpeed</DisplayName>
    <Description>Main-shaft winding speed [rad/s, &gt; 0, winding sense].</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.Commands</Reference>
      <Reference ReferenceType="HasProperty">ns=1;s=Winder.Commands.SetWindingSpeed.InputArguments</Reference>
      <Reference ReferenceType="HasProperty">ns=1;s=Winder.Commands.SetWindingSpeed.OutputArguments</Reference>
    </References>
  </UAMethod>
  <UAVariable NodeId="ns=1;s=Winder.Commands.SetWindingSpeed.InputArguments" BrowseName="0:InputArguments" ParentNodeId="ns=1;s=Winder.Commands.SetWindingSpeed" ValueRank="1" ArrayDimensions="0" DataType="Argument">
    <DisplayName>InputArguments</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.Commands.SetWindingSpeed</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:ListOfExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>value</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=11</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>main-shaft winding speed [rad/s, &gt; 0]</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
      </uax:ListOfExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.Commands.SetWindingSpeed.OutputArguments" BrowseName="0:OutputArguments" ParentNodeId="ns=1;s=Winder.Commands.SetWindingSpeed" ValueRank="1" ArrayDimensions="0" DataType="Argument">
    <DisplayName>OutputArguments</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.Commands.SetWindingSpeed</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:ListOfExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>Status</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=6</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>0 done, 1 refused (nothing moved), 2 fault (the machine is in its safe state), 3 aborted (held at a safe point, at rest)</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>Message</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=12</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>the controller's message for a refusal, fault or abort ("" when done)</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>MachineTime</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=11</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>machine time when the command ended [s]</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>EventSequence</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=7</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>sequence number of the last MachineEvent the command emitted</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>SignalSequence</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=7</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>sequence number of the last SignalBlock the command emitted</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>Data</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=12</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>JSON result: the machine snapshot for Checkpoint, else ""</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
      </uax:ListOfExtensionObject>
    </Value>
  </UAVariable>
  <UAMethod NodeId="ns=1;s=Winder.Commands.SwitchRelays" BrowseName="1:SwitchRelays" ParentNodeId="ns=1;s=Winder.Commands">
    <DisplayName>SwitchRelays</DisplayName>
    <Description>Ride relay board: False = slip ring 1 to unit A, ring 2 to B; True = crossed.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.Commands</Reference>
      <Reference ReferenceType="HasProperty">ns=1;s=Winder.Commands.SwitchRelays.InputArguments</Reference>
      <Reference ReferenceType="HasProperty">ns=1;s=Winder.Commands.SwitchRelays.OutputArguments</Reference>
    </References>
  </UAMethod>
  <UAVariable NodeId="ns=1;s=Winder.Commands.SwitchRelays.InputArguments" BrowseName="0:InputArguments" ParentNodeId="ns=1;s=Winder.Commands.SwitchRelays" ValueRank="1" ArrayDimensions="0" DataType="Argument">
    <DisplayName>InputArguments</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.Commands.SwitchRelays</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:ListOfExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>switched</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=1</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>false: slip ring 1 to unit A, ring 2 to B; true: crossed</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
      </uax:ListOfExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.Commands.SwitchRelays.OutputArguments" BrowseName="0:OutputArguments" ParentNodeId="ns=1;s=Winder.Commands.SwitchRelays" ValueRank="1" ArrayDimensions="0" DataType="Argument">
    <DisplayName>OutputArguments</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.Commands.SwitchRelays</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:ListOfExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>Status</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=6</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>0 done, 1 refused (nothing moved), 2 fault (the machine is in its safe state), 3 aborted (held at a safe point, at rest)</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>Message</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=12</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>the controller's message for a refusal, fault or abort ("" when done)</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>MachineTime</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=11</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>machine time when the command ended [s]</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>EventSequence</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=7</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>sequence number of the last MachineEvent the command emitted</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>SignalSequence</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=7</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>sequence number of the last SignalBlock the command emitted</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>Data</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=12</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>JSON result: the machine snapshot for Checkpoint, else ""</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
      </uax:ListOfExtensionObject>
    </Value>
  </UAVariable>
  <UAMethod NodeId="ns=1;s=Winder.Commands.Unclamp" BrowseName="1:Unclamp" ParentNodeId="ns=1;s=Winder.Commands">
    <DisplayName>Unclamp</DisplayName>
    <Description>Open the ride clamp holding ``unit`` (the coupler must hold it).</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.Commands</Reference>
      <Reference ReferenceType="HasProperty">ns=1;s=Winder.Commands.Unclamp.InputArguments</Reference>
      <Reference ReferenceType="HasProperty">ns=1;s=Winder.Commands.Unclamp.OutputArguments</Reference>
    </References>
  </UAMethod>
  <UAVariable NodeId="ns=1;s=Winder.Commands.Unclamp.InputArguments" BrowseName="0:InputArguments" ParentNodeId="ns=1;s=Winder.Commands.Unclamp" ValueRank="1" ArrayDimensions="0" DataType="Argument">
    <DisplayName>InputArguments</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.Commands.Unclamp</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:ListOfExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>unit</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=12</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>supply unit: A or B</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
      </uax:ListOfExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.Commands.Unclamp.OutputArguments" BrowseName="0:OutputArguments" ParentNodeId="ns=1;s=Winder.Commands.Unclamp" ValueRank="1" ArrayDimensions="0" DataType="Argument">
    <DisplayName>OutputArguments</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.Commands.Unclamp</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:ListOfExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>Status</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=6</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>0 done, 1 refused (nothing moved), 2 fault (the machine is in its safe state), 3 aborted (held at a safe point, at rest)</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>Message</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=12</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>the controller's message for a refusal, fault or abort ("" when done)</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>MachineTime</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=11</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>machine time when the command ended [s]</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>EventSequence</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=7</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>sequence number of the last MachineEvent the command emitted</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>SignalSequence</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=7</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>sequence number of the last SignalBlock the command emitted</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>Data</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=12</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>JSON result: the machine snapshot for Checkpoint, else ""</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
      </uax:ListOfExtensionObject>
    </Value>
  </UAVariable>
  <UAMethod NodeId="ns=1;s=Winder.Commands.WindLayer" BrowseName="1:WindLayer" ParentNodeId="ns=1;s=Winder.Commands">
    <DisplayName>WindLayer</DisplayName>
    <Description>Wind layer ``index`` (1 = on the mandrel) of the plan with ``unit`` paying out in
machine ``configuration`` (``a``-``d``, thesis Fig. 2.1): ``turns`` at ``radius`` [m,
fiber centre], from fiber position ``s_start`` to ``s_end`` [m from the fiber's
midpoint; half A negative], x traversing ``direction`` (+1/-1) at ``pitch`` [m per
turn]. ``x_start`` [m from the spool's mid-plane]: the axial centre of the first turn
(the turns run to ``x_start + direction pitch (turns - 1)``); None: from where x is.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.Commands</Reference>
      <Reference ReferenceType="HasProperty">ns=1;s=Winder.Commands.WindLayer.InputArguments</Reference>
      <Reference ReferenceType="HasProperty">ns=1;s=Winder.Commands.WindLayer.OutputArguments</Reference>
    </References>
  </UAMethod>
  <UAVariable NodeId="ns=1;s=Winder.Commands.WindLayer.InputArguments" BrowseName="0:InputArguments" ParentNodeId="ns=1;s=Winder.Commands.WindLayer" ValueRank="1" ArrayDimensions="0" DataType="Argument">
    <DisplayName>InputArguments</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.Commands.WindLayer</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:ListOfExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>index</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=6</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>layer number of the plan (1: on the mandrel)</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>unit</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=12</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>supply unit: A or B</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>configuration</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=12</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>machine configuration a, b, c or d (thesis Fig. 2.1)</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>direction</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=6</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>traverse direction: +1 towards +x, -1 towards -x</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>turns</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=6</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>turns to wind (&gt; 0)</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>radius</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=11</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>winding radius at the fiber centre [m]</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>s_start</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=11</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>fiber position where the layer starts [m from the fiber's midpoint; half A negative]</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>s_end</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=11</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>fiber position where the layer ends [m from the fiber's midpoint; half A negative]</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>pitch</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=11</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>optional: axial advance per turn [m, &gt;= 0] (absent: x stays)</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>x_start</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=11</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>optional: axial centre of the first turn [m from the spool's mid-plane] (absent: from where x is)</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
      </uax:ListOfExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.Commands.WindLayer.OutputArguments" BrowseName="0:OutputArguments" ParentNodeId="ns=1;s=Winder.Commands.WindLayer" ValueRank="1" ArrayDimensions="0" DataType="Argument">
    <DisplayName>OutputArguments</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.Commands.WindLayer</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:ListOfExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>Status</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=6</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>0 done, 1 refused (nothing moved), 2 fault (the machine is in its safe state), 3 aborted (held at a safe point, at rest)</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>Message</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=12</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>the controller's message for a refusal, fault or abort ("" when done)</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>MachineTime</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=11</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>machine time when the command ended [s]</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>EventSequence</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=7</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>sequence number of the last MachineEvent the command emitted</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>SignalSequence</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=7</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>sequence number of the last SignalBlock the command emitted</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>Data</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=12</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>JSON result: the machine snapshot for Checkpoint, else ""</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
      </uax:ListOfExtensionObject>
    </Value>
  </UAVariable>
  <UAMethod NodeId="ns=1;s=Winder.Commands.WindTurns" BrowseName="1:WindTurns" ParentNodeId="ns=1;s=Winder.Commands">
    <DisplayName>WindTurns</DisplayName>
    <Description>Wind ``turns`` (&gt; 0) with the paying unit at the winding speed, x traversing
``direction`` (+1 towards +x, -1 towards -x) at ``pitch`` [m per turn, &gt;= 0; None: x
stays]; the shaft starts and ends at rest.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.Commands</Reference>
      <Reference ReferenceType="HasProperty">ns=1;s=Winder.Commands.WindTurns.InputArguments</Reference>
      <Reference ReferenceType="HasProperty">ns=1;s=Winder.Commands.WindTurns.OutputArguments</Reference>
    </References>
  </UAMethod>
  <UAVariable NodeId="ns=1;s=Winder.Commands.WindTurns.InputArguments" BrowseName="0:InputArguments" ParentNodeId="ns=1;s=Winder.Commands.WindTurns" ValueRank="1" ArrayDimensions="0" DataType="Argument">
    <DisplayName>InputArguments</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.Commands.WindTurns</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:ListOfExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>turns</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=11</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>turns to wind (&gt; 0)</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>direction</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=6</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>traverse direction: +1 towards +x, -1 towards -x</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>pitch</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=11</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>optional: axial advance per turn [m, &gt;= 0] (absent: x stays)</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
      </uax:ListOfExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.Commands.WindTurns.OutputArguments" BrowseName="0:OutputArguments" ParentNodeId="ns=1;s=Winder.Commands.WindTurns" ValueRank="1" ArrayDimensions="0" DataType="Argument">
    <DisplayName>OutputArguments</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.Commands.WindTurns</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:ListOfExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>Status</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=6</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>0 done, 1 refused (nothing moved), 2 fault (the machine is in its safe state), 3 aborted (held at a safe point, at rest)</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>Message</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=12</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>the controller's message for a refusal, fault or abort ("" when done)</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>MachineTime</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=11</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>machine time when the command ended [s]</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>EventSequence</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=7</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>sequence number of the last MachineEvent the command emitted</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>SignalSequence</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=7</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>sequence number of the last SignalBlock the command emitted</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=297</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:Argument>
              <uax:Name>Data</uax:Name>
              <uax:DataType>
                <uax:Identifier>i=12</uax:Identifier>
              </uax:DataType>
              <uax:ValueRank>-1</uax:ValueRank>
              <uax:ArrayDimensions />
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>JSON result: the machine snapshot for Checkpoint, else ""</uax:Text>
              </uax:Description>
            </uax:Argument>
          </uax:Body>
        </uax:ExtensionObject>
      </uax:ListOfExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.EmergencyStop" BrowseName="1:EmergencyStop" ParentNodeId="ns=1;s=Winder" DataType="Boolean">
    <DisplayName>EmergencyStop</DisplayName>
    <Description>the emergency stop is active (ClearFaults releases it)</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
    <Value>
      <uax:Boolean>false</uax:Boolean>
    </Value>
  </UAVariable>
  <UAObject NodeId="ns=1;s=Winder.Events" BrowseName="1:Events" ParentNodeId="ns=1;s=Winder">
    <DisplayName>Events</DisplayName>
    <Description>Events</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=58</Reference>
      <Reference ReferenceType="HasComponent">ns=1;s=Winder.Events.LastSequence</Reference>
      <Reference ReferenceType="HasComponent">ns=1;s=Winder.Events.LastSignalSequence</Reference>
    </References>
  </UAObject>
  <UAVariable NodeId="ns=1;s=Winder.Events.LastSequence" BrowseName="1:LastSequence" ParentNodeId="ns=1;s=Winder.Events" DataType="UInt32">
    <DisplayName>LastSequence</DisplayName>
    <Description>Sequence of the last MachineEvent emitted (0: none yet): a host that subscribes later starts after it, the events before it are not its run's</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.Events</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
    <Value>
      <uax:UInt32>0</uax:UInt32>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.Events.LastSignalSequence" BrowseName="1:LastSignalSequence" ParentNodeId="ns=1;s=Winder.Events" DataType="UInt32">
    <DisplayName>LastSignalSequence</DisplayName>
    <Description>Sequence of the last SignalBlock emitted (0: none yet)</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.Events</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
    <Value>
      <uax:UInt32>0</uax:UInt32>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.Fault" BrowseName="1:Fault" ParentNodeId="ns=1;s=Winder" DataType="String">
    <DisplayName>Fault</DisplayName>
    <Description>the fault holding the machine in its safe state ("": none)</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
    <Value>
      <uax:String />
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.FaultKind" BrowseName="1:FaultKind" ParentNodeId="ns=1;s=Winder" DataType="String">
    <DisplayName>FaultKind</DisplayName>
    <Description>that fault's kind (fiber_break, emergency_stop, ...; "": none)</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
    <Value>
      <uax:String />
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.FaultTarget" BrowseName="1:FaultTarget" ParentNodeId="ns=1;s=Winder" DataType="String">
    <DisplayName>FaultTarget</DisplayName>
    <Description>the unit or axis that fault struck ("": none or the machine)</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
    <Value>
      <uax:String />
    </Value>
  </UAVariable>
  <UAObject NodeId="ns=1;s=Winder.Heartbeat" BrowseName="1:Heartbeat" ParentNodeId="ns=1;s=Winder">
    <DisplayName>Heartbeat</DisplayName>
    <Description>Heartbeat</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=58</Reference>
      <Reference ReferenceType="HasComponent">ns=1;s=Winder.Heartbeat.Counter</Reference>
      <Reference ReferenceType="HasComponent">ns=1;s=Winder.Heartbeat.Timeout</Reference>
      <Reference ReferenceType="HasComponent">ns=1;s=Winder.Heartbeat.Tripped</Reference>
    </References>
  </UAObject>
  <UAVariable NodeId="ns=1;s=Winder.Heartbeat.Counter" BrowseName="1:Counter" ParentNodeId="ns=1;s=Winder.Heartbeat" DataType="UInt32" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>Counter</DisplayName>
    <Description>written by the supervising host, changed at least every Heartbeat/Timeout; the controller's watchdog trips when it stops changing</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.Heartbeat</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
    <Value>
      <uax:UInt32>0</uax:UInt32>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.Heartbeat.Timeout" BrowseName="1:Timeout" ParentNodeId="ns=1;s=Winder.Heartbeat" DataType="Double">
    <DisplayName>Timeout</DisplayName>
    <Description>the watchdog's timeout [s]</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.Heartbeat</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=17497</Reference>
      <Reference ReferenceType="HasProperty">ns=1;s=Winder.Heartbeat.Timeout.EngineeringUnits</Reference>
    </References>
    <Value>
      <uax:Double>0.0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.Heartbeat.Timeout.EngineeringUnits" BrowseName="0:EngineeringUnits" ParentNodeId="ns=1;s=Winder.Heartbeat.Timeout" DataType="EUInformation">
    <DisplayName>EngineeringUnits</DisplayName>
    <Description>unit (UNECE code)</Description>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.Heartbeat.Timeout</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject>
        <uax:TypeId>
          <uax:Identifier>i=888</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:EUInformation>
            <uax:NamespaceUri>http://www.opcfoundation.org/UA/units/un/cefact</uax:NamespaceUri>
            <uax:UnitId>5457219</uax:UnitId>
            <uax:DisplayName>
              <uax:Locale>en</uax:Locale>
              <uax:Text>s</uax:Text>
            </uax:DisplayName>
            <uax:Description>
              <uax:Locale>en</uax:Locale>
              <uax:Text>second</uax:Text>
            </uax:Description>
          </uax:EUInformation>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.Heartbeat.Tripped" BrowseName="1:Tripped" ParentNodeId="ns=1;s=Winder.Heartbeat" DataType="Boolean">
    <DisplayName>Tripped</DisplayName>
    <Description>the watchdog tripped: the machine was brought to its safe state (shaft stopped, units OFF, brakes on); cleared when the heartbeat comes back</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.Heartbeat</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
    <Value>
      <uax:Boolean>false</uax:Boolean>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.Held" BrowseName="1:Held" ParentNodeId="ns=1;s=Winder" DataType="Boolean">
    <DisplayName>Held</DisplayName>
    <Description>a running wind is held at a safe point, waiting for ResumeHold</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
    <Value>
      <uax:Boolean>false</uax:Boolean>
    </Value>
  </UAVariable>
  <UAObject NodeId="ns=1;s=Winder.Identification" BrowseName="1:Identification" ParentNodeId="ns=1;s=Winder">
    <DisplayName>Identification</DisplayName>
    <Description>Identification</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=58</Reference>
      <Reference ReferenceType="HasComponent">ns=1;s=Winder.Identification.Manufacturer</Reference>
      <Reference ReferenceType="HasComponent">ns=1;s=Winder.Identification.Model</Reference>
      <Reference ReferenceType="HasComponent">ns=1;s=Winder.Identification.SerialNumber</Reference>
      <Reference ReferenceType="HasComponent">ns=1;s=Winder.Identification.ProductInstanceUri</Reference>
      <Reference ReferenceType="HasComponent">ns=1;s=Winder.Identification.SoftwareRevision</Reference>
      <Reference ReferenceType="HasComponent">ns=1;s=Winder.Identification.ModelVersion</Reference>
    </References>
  </UAObject>
  <UAVariable NodeId="ns=1;s=Winder.Identification.Manufacturer" BrowseName="1:Manufacturer" ParentNodeId="ns=1;s=Winder.Identification" DataType="String">
    <DisplayName>Manufacturer</DisplayName>
    <Description>OPC 40001 identification: Manufacturer</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.Identification</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
    <Value>
      <uax:String />
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.Identification.Model" BrowseName="1:Model" ParentNodeId="ns=1;s=Winder.Identification" DataType="String">
    <DisplayName>Model</DisplayName>
    <Description>OPC 40001 identification: Model</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.Identification</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
    <Value>
      <uax:String />
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.Identification.ModelVersion" BrowseName="1:ModelVersion" ParentNodeId="ns=1;s=Winder.Identification" DataType="String">
    <DisplayName>ModelVersion</DisplayName>
    <Description>version of this information model (a client refuses another)</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.Identification</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
    <Value>
      <uax:String>3</uax:String>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.Identification.ProductInstanceUri" BrowseName="1:ProductInstanceUri" ParentNodeId="ns=1;s=Winder.Identification" DataType="String">
    <DisplayName>ProductInstanceUri</DisplayName>
    <Description>OPC 40001 identification: ProductInstanceUri</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.Identification</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
    <Value>
      <uax:String />
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.Identification.SerialNumber" BrowseName="1:SerialNumber" ParentNodeId="ns=1;s=Winder.Identification" DataType="String">
    <DisplayName>SerialNumber</DisplayName>
    <Description>OPC 40001 identification: SerialNumber</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.Identification</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
    <Value>
      <uax:String />
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.Identification.SoftwareRevision" BrowseName="1:SoftwareRevision" ParentNodeId="ns=1;s=Winder.Identification" DataType="String">
    <DisplayName>SoftwareRevision</DisplayName>
    <Description>OPC 40001 identification: SoftwareRevision</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.Identification</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
    <Value>
      <uax:String />
    </Value>
  </UAVariable>
  <UAObject NodeId="ns=1;s=Winder.MachineConfiguration" BrowseName="1:MachineConfiguration" ParentNodeId="ns=1;s=Winder">
    <DisplayName>MachineConfiguration</DisplayName>
    <Description>MachineConfiguration</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=58</Reference>
      <Reference ReferenceType="HasComponent">ns=1;s=Winder.MachineConfiguration.Toml</Reference>
      <Reference ReferenceType="HasComponent">ns=1;s=Winder.MachineConfiguration.Version</Reference>
    </References>
  </UAObject>
  <UAVariable NodeId="ns=1;s=Winder.MachineConfiguration.Toml" BrowseName="1:Toml" ParentNodeId="ns=1;s=Winder.MachineConfiguration" DataType="String">
    <DisplayName>Toml</DisplayName>
    <Description>the machine file the controller runs (fogwind's machine TOML: geometry, limits, tension loops): a host's dry run runs on it</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.MachineConfiguration</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
    <Value>
      <uax:String />
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.MachineConfiguration.Version" BrowseName="1:Version" ParentNodeId="ns=1;s=Winder.MachineConfiguration" DataType="String">
    <DisplayName>Version</DisplayName>
    <Description>that file's version: the SHA-256 of its text (hex); a host refuses a configuration whose text does not hash to it</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.MachineConfiguration</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
    <Value>
      <uax:String />
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.MachineTime" BrowseName="1:MachineTime" ParentNodeId="ns=1;s=Winder" DataType="Double">
    <DisplayName>MachineTime</DisplayName>
    <Description>machine time since the controller started [s]</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=17497</Reference>
      <Reference ReferenceType="HasProperty">ns=1;s=Winder.MachineTime.EngineeringUnits</Reference>
    </References>
    <Value>
      <uax:Double>0.0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.MachineTime.EngineeringUnits" BrowseName="0:EngineeringUnits" ParentNodeId="ns=1;s=Winder.MachineTime" DataType="EUInformation">
    <DisplayName>EngineeringUnits</DisplayName>
    <Description>unit (UNECE code)</Description>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.MachineTime</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject>
        <uax:TypeId>
          <uax:Identifier>i=888</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:EUInformation>
            <uax:NamespaceUri>http://www.opcfoundation.org/UA/units/un/cefact</uax:NamespaceUri>
            <uax:UnitId>5457219</uax:UnitId>
            <uax:DisplayName>
              <uax:Locale>en</uax:Locale>
              <uax:Text>s</uax:Text>
            </uax:DisplayName>
            <uax:Description>
              <uax:Locale>en</uax:Locale>
              <uax:Text>second</uax:Text>
            </uax:Description>
          </uax:EUInformation>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAObject NodeId="ns=1;s=Winder.MachineryBuildingBlocks" BrowseName="1:MachineryBuildingBlocks" ParentNodeId="ns=1;s=Winder">
    <DisplayName>MachineryBuildingBlocks</DisplayName>
    <Description>MachineryBuildingBlocks</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=58</Reference>
      <Reference ReferenceType="HasComponent">ns=1;s=Winder.MachineryBuildingBlocks.MachineryItemState</Reference>
      <Reference ReferenceType="HasComponent">ns=1;s=Winder.MachineryBuildingBlocks.MachineryOperationMode</Reference>
    </References>
  </UAObject>
  <UAObject NodeId="ns=1;s=Winder.MachineryBuildingBlocks.MachineryItemState" BrowseName="1:MachineryItemState" ParentNodeId="ns=1;s=Winder.MachineryBuildingBlocks">
    <DisplayName>MachineryItemState</DisplayName>
    <Description>MachineryItemState</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.MachineryBuildingBlocks</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=58</Reference>
      <Reference ReferenceType="HasComponent">ns=1;s=Winder.MachineryBuildingBlocks.MachineryItemState.CurrentState</Reference>
    </References>
  </UAObject>
  <UAVariable NodeId="ns=1;s=Winder.MachineryBuildingBlocks.MachineryItemState.CurrentState" BrowseName="1:CurrentState" ParentNodeId="ns=1;s=Winder.MachineryBuildingBlocks.MachineryItemState" DataType="String">
    <DisplayName>CurrentState</DisplayName>
    <Description>OPC 40001 MachineryItemState: NotAvailable, OutOfService, NotExecuting, Executing</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.MachineryBuildingBlocks.MachineryItemState</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
    <Value>
      <uax:String />
    </Value>
  </UAVariable>
  <UAObject NodeId="ns=1;s=Winder.MachineryBuildingBlocks.MachineryOperationMode" BrowseName="1:MachineryOperationMode" ParentNodeId="ns=1;s=Winder.MachineryBuildingBlocks">
    <DisplayName>MachineryOperationMode</DisplayName>
    <Description>MachineryOperationMode</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.MachineryBuildingBlocks</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=58</Reference>
      <Reference ReferenceType="HasComponent">ns=1;s=Winder.MachineryBuildingBlocks.MachineryOperationMode.CurrentState</Reference>
    </References>
  </UAObject>
  <UAVariable NodeId="ns=1;s=Winder.MachineryBuildingBlocks.MachineryOperationMode.CurrentState" BrowseName="1:CurrentState" ParentNodeId="ns=1;s=Winder.MachineryBuildingBlocks.MachineryOperationMode" DataType="String">
    <DisplayName>CurrentState</DisplayName>
    <Description>OPC 40001 MachineryOperationMode: None, Maintenance, Setup, Processing</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.MachineryBuildingBlocks.MachineryOperationMode</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
    <Value>
      <uax:String />
    </Value>
  </UAVariable>
  <UAObject NodeId="ns=1;s=Winder.MainShaft" BrowseName="1:MainShaft" ParentNodeId="ns=1;s=Winder">
    <DisplayName>MainShaft</DisplayName>
    <Description>MainShaft</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=58</Reference>
      <Reference ReferenceType="HasComponent">ns=1;s=Winder.MainShaft.Angle</Reference>
      <Reference ReferenceType="HasComponent">ns=1;s=Winder.MainShaft.Speed</Reference>
      <Reference ReferenceType="HasComponent">ns=1;s=Winder.MainShaft.CoilBuild</Reference>
      <Reference ReferenceType="HasComponent">ns=1;s=Winder.MainShaft.HubRadius</Reference>
    </References>
  </UAObject>
  <UAVariable NodeId="ns=1;s=Winder.MainShaft.Angle" BrowseName="1:Angle" ParentNodeId="ns=1;s=Winder.MainShaft" DataType="Double">
    <DisplayName>Angle</DisplayName>
    <Description>main-shaft angle, wrapped to [0, 2 pi) [rad]</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.MainShaft</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=17570</Reference>
      <Reference ReferenceType="HasProperty">ns=1;s=Winder.MainShaft.Angle.EngineeringUnits</Reference>
      <Reference ReferenceType="HasProperty">ns=1;s=Winder.MainShaft.Angle.EURange</Reference>
    </References>
    <Value>
      <uax:Double>0.0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.MainShaft.Angle.EURange" BrowseName="0:EURange" ParentNodeId="ns=1;s=Winder.MainShaft.Angle" DataType="Range">
    <DisplayName>EURange</DisplayName>
    <Description>the range the value is expected in [its unit]</Description>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.MainShaft.Angle</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject>
        <uax:TypeId>
          <uax:Identifier>i=885</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:Range>
            <uax:Low>0.0</uax:Low>
            <uax:High>6.283185307179586</uax:High>
          </uax:Range>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.MainShaft.Angle.EngineeringUnits" BrowseName="0:EngineeringUnits" ParentNodeId="ns=1;s=Winder.MainShaft.Angle" DataType="EUInformation">
    <DisplayName>EngineeringUnits</DisplayName>
    <Description>unit (UNECE code)</Description>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.MainShaft.Angle</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject>
        <uax:TypeId>
          <uax:Identifier>i=888</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:EUInformation>
            <uax:NamespaceUri>http://www.opcfoundation.org/UA/units/un/cefact</uax:NamespaceUri>
            <uax:UnitId>4405297</uax:UnitId>
            <uax:DisplayName>
              <uax:Locale>en</uax:Locale>
              <uax:Text>rad</uax:Text>
            </uax:DisplayName>
            <uax:Description>
              <uax:Locale>en</uax:Locale>
              <uax:Text>radian</uax:Text>
            </uax:Description>
          </uax:EUInformation>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.MainShaft.CoilBuild" BrowseName="1:CoilBuild" ParentNodeId="ns=1;s=Winder.MainShaft" DataType="Double">
    <DisplayName>CoilBuild</DisplayName>
    <Description>radial build of the coil on the hub [m]</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.MainShaft</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=17570</Reference>
      <Reference ReferenceType="HasProperty">ns=1;s=Winder.MainShaft.CoilBuild.EngineeringUnits</Reference>
      <Reference ReferenceType="HasProperty">ns=1;s=Winder.MainShaft.CoilBuild.EURange</Reference>
    </References>
    <Value>
      <uax:Double>0.0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.MainShaft.CoilBuild.EURange" BrowseName="0:EURange" ParentNodeId="ns=1;s=Winder.MainShaft.CoilBuild" DataType="Range">
    <DisplayName>EURange</DisplayName>
    <Description>the range the value is expected in [its unit]</Description>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.MainShaft.CoilBuild</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject>
        <uax:TypeId>
          <uax:Identifier>i=885</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:Range>
            <uax:Low>0.0</uax:Low>
            <uax:High>0.0172</uax:High>
          </uax:Range>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.MainShaft.CoilBuild.EngineeringUnits" BrowseName="0:EngineeringUnits" ParentNodeId="ns=1;s=Winder.MainShaft.CoilBuild" DataType="EUInformation">
    <DisplayName>EngineeringUnits</DisplayName>
    <Description>unit (UNECE code)</Description>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.MainShaft.CoilBuild</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject>
        <uax:TypeId>
          <uax:Identifier>i=888</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:EUInformation>
            <uax:NamespaceUri>http://www.opcfoundation.org/UA/units/un/cefact</uax:NamespaceUri>
            <uax:UnitId>5067858</uax:UnitId>
            <uax:DisplayName>
              <uax:Locale>en</uax:Locale>
              <uax:Text>m</uax:Text>
            </uax:DisplayName>
            <uax:Description>
              <uax:Locale>en</uax:Locale>
              <uax:Text>metre</uax:Text>
            </uax:Description>
          </uax:EUInformation>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.MainShaft.HubRadius" BrowseName="1:HubRadius" ParentNodeId="ns=1;s=Winder.MainShaft" DataType="Double">
    <DisplayName>HubRadius</DisplayName>
    <Description>product spool's hub radius [m]</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.MainShaft</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=17570</Reference>
      <Reference ReferenceType="HasProperty">ns=1;s=Winder.MainShaft.HubRadius.EngineeringUnits</Reference>
      <Reference ReferenceType="HasProperty">ns=1;s=Winder.MainShaft.HubRadius.EURange</Reference>
    </References>
    <Value>
      <uax:Double>0.0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.MainShaft.HubRadius.EURange" BrowseName="0:EURange" ParentNodeId="ns=1;s=Winder.MainShaft.HubRadius" DataType="Range">
    <DisplayName>EURange</DisplayName>
    <Description>the range the value is expected in [its unit]</Description>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.MainShaft.HubRadius</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject>
        <uax:TypeId>
          <uax:Identifier>i=885</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:Range>
            <uax:Low>0.0</uax:Low>
            <uax:High>0.03</uax:High>
          </uax:Range>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.MainShaft.HubRadius.EngineeringUnits" BrowseName="0:EngineeringUnits" ParentNodeId="ns=1;s=Winder.MainShaft.HubRadius" DataType="EUInformation">
    <DisplayName>EngineeringUnits</DisplayName>
    <Description>unit (UNECE code)</Description>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.MainShaft.HubRadius</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject>
        <uax:TypeId>
          <uax:Identifier>i=888</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:EUInformation>
            <uax:NamespaceUri>http://www.opcfoundation.org/UA/units/un/cefact</uax:NamespaceUri>
            <uax:UnitId>5067858</uax:UnitId>
            <uax:DisplayName>
              <uax:Locale>en</uax:Locale>
              <uax:Text>m</uax:Text>
            </uax:DisplayName>
            <uax:Description>
              <uax:Locale>en</uax:Locale>
              <uax:Text>metre</uax:Text>
            </uax:Description>
          </uax:EUInformation>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.MainShaft.Speed" BrowseName="1:Speed" ParentNodeId="ns=1;s=Winder.MainShaft" DataType="Double">
    <DisplayName>Speed</DisplayName>
    <Description>main-shaft speed, winding sense positive [rad/s]</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.MainShaft</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=17570</Reference>
      <Reference ReferenceType="HasProperty">ns=1;s=Winder.MainShaft.Speed.EngineeringUnits</Reference>
      <Reference ReferenceType="HasProperty">ns=1;s=Winder.MainShaft.Speed.EURange</Reference>
    </References>
    <Value>
      <uax:Double>0.0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.MainShaft.Speed.EURange" BrowseName="0:EURange" ParentNodeId="ns=1;s=Winder.MainShaft.Speed" DataType="Range">
    <DisplayName>EURange</DisplayName>
    <Description>the range the value is expected in [its unit]</Description>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.MainShaft.Speed</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject>
        <uax:TypeId>
          <uax:Identifier>i=885</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:Range>
            <uax:Low>-5.235987755982989</uax:Low>
            <uax:High>5.235987755982989</uax:High>
          </uax:Range>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.MainShaft.Speed.EngineeringUnits" BrowseName="0:EngineeringUnits" ParentNodeId="ns=1;s=Winder.MainShaft.Speed" DataType="EUInformation">
    <DisplayName>EngineeringUnits</DisplayName>
    <Description>unit (UNECE code)</Description>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.MainShaft.Speed</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject>
        <uax:TypeId>
          <uax:Identifier>i=888</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:EUInformation>
            <uax:NamespaceUri>http://www.opcfoundation.org/UA/units/un/cefact</uax:NamespaceUri>
            <uax:UnitId>12865</uax:UnitId>
            <uax:DisplayName>
              <uax:Locale>en</uax:Locale>
              <uax:Text>rad/s</uax:Text>
            </uax:DisplayName>
            <uax:Description>
              <uax:Locale>en</uax:Locale>
              <uax:Text>radian per second</uax:Text>
            </uax:Description>
          </uax:EUInformation>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.Powered" BrowseName="1:Powered" ParentNodeId="ns=1;s=Winder" DataType="Boolean">
    <DisplayName>Powered</DisplayName>
    <Description>the machine's DIO start-up is done</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
    <Value>
      <uax:Boolean>false</uax:Boolean>
    </Value>
  </UAVariable>
  <UAObject NodeId="ns=1;s=Winder.Relays" BrowseName="1:Relays" ParentNodeId="ns=1;s=Winder">
    <DisplayName>Relays</DisplayName>
    <Description>Relays</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=58</Reference>
      <Reference ReferenceType="HasComponent">ns=1;s=Winder.Relays.Swapped</Reference>
    </References>
  </UAObject>
  <UAVariable NodeId="ns=1;s=Winder.Relays.Swapped" BrowseName="1:Swapped" ParentNodeId="ns=1;s=Winder.Relays" DataType="Boolean">
    <DisplayName>Swapped</DisplayName>
    <Description>ride relay board crossed (slip ring 1 to B, 2 to A)</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.Relays</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
    <Value>
      <uax:Boolean>false</uax:Boolean>
    </Value>
  </UAVariable>
  <UAObject NodeId="ns=1;s=Winder.RideClamps" BrowseName="1:RideClamps" ParentNodeId="ns=1;s=Winder">
    <DisplayName>RideClamps</DisplayName>
    <Description>RideClamps</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=58</Reference>
      <Reference ReferenceType="HasComponent">ns=1;s=Winder.RideClamps.Clamp1</Reference>
      <Reference ReferenceType="HasComponent">ns=1;s=Winder.RideClamps.Clamp2</Reference>
    </References>
  </UAObject>
  <UAObject NodeId="ns=1;s=Winder.RideClamps.Clamp1" BrowseName="1:Clamp1" ParentNodeId="ns=1;s=Winder.RideClamps">
    <DisplayName>Clamp1</DisplayName>
    <Description>Clamp1</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.RideClamps</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=58</Reference>
      <Reference ReferenceType="HasComponent">ns=1;s=Winder.RideClamps.Clamp1.Closed</Reference>
      <Reference ReferenceType="HasComponent">ns=1;s=Winder.RideClamps.Clamp1.Unit</Reference>
      <Reference ReferenceType="HasComponent">ns=1;s=Winder.RideClamps.Clamp1.Detected</Reference>
    </References>
  </UAObject>
  <UAVariable NodeId="ns=1;s=Winder.RideClamps.Clamp1.Closed" BrowseName="1:Closed" ParentNodeId="ns=1;s=Winder.RideClamps.Clamp1" DataType="Boolean">
    <DisplayName>Closed</DisplayName>
    <Description>ride clamp 1 closed</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.RideClamps.Clamp1</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
    <Value>
      <uax:Boolean>false</uax:Boolean>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.RideClamps.Clamp1.Detected" BrowseName="1:Detected" ParentNodeId="ns=1;s=Winder.RideClamps.Clamp1" DataType="Boolean">
    <DisplayName>Detected</DisplayName>
    <Description>ride clamp 1's presence detection sees a unit</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.RideClamps.Clamp1</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
    <Value>
      <uax:Boolean>false</uax:Boolean>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.RideClamps.Clamp1.Unit" BrowseName="1:Unit" ParentNodeId="ns=1;s=Winder.RideClamps.Clamp1" DataType="String">
    <DisplayName>Unit</DisplayName>
    <Description>unit held by ride clamp 1 ("": none)</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.RideClamps.Clamp1</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
    <Value>
      <uax:String />
    </Value>
  </UAVariable>
  <UAObject NodeId="ns=1;s=Winder.RideClamps.Clamp2" BrowseName="1:Clamp2" ParentNodeId="ns=1;s=Winder.RideClamps">
    <DisplayName>Clamp2</DisplayName>
    <Description>Clamp2</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.RideClamps</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=58</Reference>
      <Reference ReferenceType="HasComponent">ns=1;s=Winder.RideClamps.Clamp2.Closed</Reference>
      <Reference ReferenceType="HasComponent">ns=1;s=Winder.RideClamps.Clamp2.Unit</Reference>
      <Reference ReferenceType="HasComponent">ns=1;s=Winder.RideClamps.Clamp2.Detected</Reference>
    </References>
  </UAObject>
  <UAVariable NodeId="ns=1;s=Winder.RideClamps.Clamp2.Closed" BrowseName="1:Closed" ParentNodeId="ns=1;s=Winder.RideClamps.Clamp2" DataType="Boolean">
    <DisplayName>Closed</DisplayName>
    <Description>ride clamp 2 closed</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.RideClamps.Clamp2</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
    <Value>
      <uax:Boolean>false</uax:Boolean>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.RideClamps.Clamp2.Detected" BrowseName="1:Detected" ParentNodeId="ns=1;s=Winder.RideClamps.Clamp2" DataType="Boolean">
    <DisplayName>Detected</DisplayName>
    <Description>ride clamp 2's presence detection sees a unit</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.RideClamps.Clamp2</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
    <Value>
      <uax:Boolean>false</uax:Boolean>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.RideClamps.Clamp2.Unit" BrowseName="1:Unit" ParentNodeId="ns=1;s=Winder.RideClamps.Clamp2" DataType="String">
    <DisplayName>Unit</DisplayName>
    <Description>unit held by ride clamp 2 ("": none)</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.RideClamps.Clamp2</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
    <Value>
      <uax:String />
    </Value>
  </UAVariable>
  <UAObject NodeId="ns=1;s=Winder.SupplyUnits" BrowseName="1:SupplyUnits" ParentNodeId="ns=1;s=Winder">
    <DisplayName>SupplyUnits</DisplayName>
    <Description>SupplyUnits</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=58</Reference>
      <Reference ReferenceType="HasComponent">ns=1;s=Winder.SupplyUnits.A</Reference>
      <Reference ReferenceType="HasComponent">ns=1;s=Winder.SupplyUnits.B</Reference>
    </References>
  </UAObject>
  <UAObject NodeId="ns=1;s=Winder.SupplyUnits.A" BrowseName="1:A" ParentNodeId="ns=1;s=Winder.SupplyUnits">
    <DisplayName>A</DisplayName>
    <Description>A</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.SupplyUnits</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=58</Reference>
      <Reference ReferenceType="HasComponent">ns=1;s=Winder.SupplyUnits.A.TensionState</Reference>
      <Reference ReferenceType="HasComponent">ns=1;s=Winder.SupplyUnits.A.TensionSetpoint</Reference>
      <Reference ReferenceType="HasComponent">ns=1;s=Winder.SupplyUnits.A.Tension</Reference>
      <Reference ReferenceType="HasComponent">ns=1;s=Winder.SupplyUnits.A.LoadCell</Reference>
      <Reference ReferenceType="HasComponent">ns=1;s=Winder.SupplyUnits.A.DancerPosition</Reference>
      <Reference ReferenceType="HasComponent">ns=1;s=Winder.SupplyUnits.A.Brake</Reference>
      <Reference ReferenceType="HasComponent">ns=1;s=Winder.SupplyUnits.A.Coupled</Reference>
      <Reference ReferenceType="HasComponent">ns=1;s=Winder.SupplyUnits.A.Clamp</Reference>
      <Reference ReferenceType="HasComponent">ns=1;s=Winder.SupplyUnits.A.Channel</Reference>
    </References>
  </UAObject>
  <UAVariable NodeId="ns=1;s=Winder.SupplyUnits.A.Brake" BrowseName="1:Brake" ParentNodeId="ns=1;s=Winder.SupplyUnits.A" DataType="Boolean">
    <DisplayName>Brake</DisplayName>
    <Description>unit A supply-spool brake engaged</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.SupplyUnits.A</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
    <Value>
      <uax:Boolean>false</uax:Boolean>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.SupplyUnits.A.Channel" BrowseName="1:Channel" ParentNodeId="ns=1;s=Winder.SupplyUnits.A" DataType="String">
    <DisplayName>Channel</DisplayName>
    <Description>control channel (A or B: load-cell compensation, gains) unit A is wired to through the slip rings and the ride relays</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.SupplyUnits.A</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
    <Value>
      <uax:String />
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.SupplyUnits.A.Clamp" BrowseName="1:Clamp" ParentNodeId="ns=1;s=Winder.SupplyUnits.A" DataType="Int32">
    <DisplayName>Clamp</DisplayName>
    <Description>ride clamp holding unit A (0: none)</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.SupplyUnits.A</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
    <Value>
      <uax:Int32>0</uax:Int32>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.SupplyUnits.A.Coupled" BrowseName="1:Coupled" ParentNodeId="ns=1;s=Winder.SupplyUnits.A" DataType="Boolean">
    <DisplayName>Coupled</DisplayName>
    <Description>unit A on the positioning system</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.SupplyUnits.A</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
    <Value>
      <uax:Boolean>false</uax:Boolean>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.SupplyUnits.A.DancerPosition" BrowseName="1:DancerPosition" ParentNodeId="ns=1;s=Winder.SupplyUnits.A" DataType="Double">
    <DisplayName>DancerPosition</DisplayName>
    <Description>unit A dancer position [m]</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.SupplyUnits.A</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=17570</Reference>
      <Reference ReferenceType="HasProperty">ns=1;s=Winder.SupplyUnits.A.DancerPosition.EngineeringUnits</Reference>
      <Reference ReferenceType="HasProperty">ns=1;s=Winder.SupplyUnits.A.DancerPosition.EURange</Reference>
    </References>
    <Value>
      <uax:Double>0.0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.SupplyUnits.A.DancerPosition.EURange" BrowseName="0:EURange" ParentNodeId="ns=1;s=Winder.SupplyUnits.A.DancerPosition" DataType="Range">
    <DisplayName>EURange</DisplayName>
    <Description>the range the value is expected in [its unit]</Description>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.SupplyUnits.A.DancerPosition</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject>
        <uax:TypeId>
          <uax:Identifier>i=885</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:Range>
            <uax:Low>-0.008</uax:Low>
            <uax:High>0.008</uax:High>
          </uax:Range>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.SupplyUnits.A.DancerPosition.EngineeringUnits" BrowseName="0:EngineeringUnits" ParentNodeId="ns=1;s=Winder.SupplyUnits.A.DancerPosition" DataType="EUInformation">
    <DisplayName>EngineeringUnits</DisplayName>
    <Description>unit (UNECE code)</Description>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.SupplyUnits.A.DancerPosition</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject>
        <uax:TypeId>
          <uax:Identifier>i=888</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:EUInformation>
            <uax:NamespaceUri>http://www.opcfoundation.org/UA/units/un/cefact</uax:NamespaceUri>
            <uax:UnitId>5067858</uax:UnitId>
            <uax:DisplayName>
              <uax:Locale>en</uax:Locale>
              <uax:Text>m</uax:Text>
            </uax:DisplayName>
            <uax:Description>
              <uax:Locale>en</uax:Locale>
              <uax:Text>metre</uax:Text>
            </uax:Description>
          </uax:EUInformation>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.SupplyUnits.A.LoadCell" BrowseName="1:LoadCell" ParentNodeId="ns=1;s=Winder.SupplyUnits.A" DataType="Double">
    <DisplayName>LoadCell</DisplayName>
    <Description>unit A load-cell reading, last sample [N]</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.SupplyUnits.A</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=17570</Reference>
      <Reference ReferenceType="HasProperty">ns=1;s=Winder.SupplyUnits.A.LoadCell.EngineeringUnits</Reference>
      <Reference ReferenceType="HasProperty">ns=1;s=Winder.SupplyUnits.A.LoadCell.EURange</Reference>
    </References>
    <Value>
      <uax:Double>0.0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.SupplyUnits.A.LoadCell.EURange" BrowseName="0:EURange" ParentNodeId="ns=1;s=Winder.SupplyUnits.A.LoadCell" DataType="Range">
    <DisplayName>EURange</DisplayName>
    <Description>the range the value is expected in [its unit]</Description>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.SupplyUnits.A.LoadCell</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject>
        <uax:TypeId>
          <uax:Identifier>i=885</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:Range>
            <uax:Low>-0.980665</uax:Low>
            <uax:High>0.980665</uax:High>
          </uax:Range>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.SupplyUnits.A.LoadCell.EngineeringUnits" BrowseName="0:EngineeringUnits" ParentNodeId="ns=1;s=Winder.SupplyUnits.A.LoadCell" DataType="EUInformation">
    <DisplayName>EngineeringUnits</DisplayName>
    <Description>unit (UNECE code)</Description>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.SupplyUnits.A.LoadCell</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject>
        <uax:TypeId>
          <uax:Identifier>i=888</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:EUInformation>
            <uax:NamespaceUri>http://www.opcfoundation.org/UA/units/un/cefact</uax:NamespaceUri>
            <uax:UnitId>5129559</uax:UnitId>
            <uax:DisplayName>
              <uax:Locale>en</uax:Locale>
              <uax:Text>N</uax:Text>
            </uax:DisplayName>
            <uax:Description>
              <uax:Locale>en</uax:Locale>
              <uax:Text>newton</uax:Text>
            </uax:Description>
          </uax:EUInformation>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.SupplyUnits.A.Tension" BrowseName="1:Tension" ParentNodeId="ns=1;s=Winder.SupplyUnits.A" DataType="Double">
    <DisplayName>Tension</DisplayName>
    <Description>unit A fiber tension at the last safe point [N] (the twin's true tension; a real controller serves its best estimate)</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.SupplyUnits.A</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=17570</Reference>
      <Reference ReferenceType="HasProperty">ns=1;s=Winder.SupplyUnits.A.Tension.EngineeringUnits</Reference>
      <Reference ReferenceType="HasProperty">ns=1;s=Winder.SupplyUnits.A.Tension.EURange</Reference>
    </References>
    <Value>
      <uax:Double>0.0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.SupplyUnits.A.Tension.EURange" BrowseName="0:EURange" ParentNodeId="ns=1;s=Winder.SupplyUnits.A.Tension" DataType="Range">
    <DisplayName>EURange</DisplayName>
    <Description>the range the value is expected in [its unit]</Description>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.SupplyUnits.A.Tension</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject>
        <uax:TypeId>
          <uax:Identifier>i=885</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:Range>
            <uax:Low>0.0</uax:Low>
            <uax:High>0.34323275</uax:High>
          </uax:Range>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.SupplyUnits.A.Tension.EngineeringUnits" BrowseName="0:EngineeringUnits" ParentNodeId="ns=1;s=Winder.SupplyUnits.A.Tension" DataType="EUInformation">
    <DisplayName>EngineeringUnits</DisplayName>
    <Description>unit (UNECE code)</Description>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.SupplyUnits.A.Tension</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject>
        <uax:TypeId>
          <uax:Identifier>i=888</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:EUInformation>
            <uax:NamespaceUri>http://www.opcfoundation.org/UA/units/un/cefact</uax:NamespaceUri>
            <uax:UnitId>5129559</uax:UnitId>
            <uax:DisplayName>
              <uax:Locale>en</uax:Locale>
              <uax:Text>N</uax:Text>
            </uax:DisplayName>
            <uax:Description>
              <uax:Locale>en</uax:Locale>
              <uax:Text>newton</uax:Text>
            </uax:Description>
          </uax:EUInformation>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.SupplyUnits.A.TensionSetpoint" BrowseName="1:TensionSetpoint" ParentNodeId="ns=1;s=Winder.SupplyUnits.A" DataType="Double">
    <DisplayName>TensionSetpoint</DisplayName>
    <Description>unit A fiber tension set point in ACTIVE [N]</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.SupplyUnits.A</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=17570</Reference>
      <Reference ReferenceType="HasProperty">ns=1;s=Winder.SupplyUnits.A.TensionSetpoint.EngineeringUnits</Reference>
      <Reference ReferenceType="HasProperty">ns=1;s=Winder.SupplyUnits.A.TensionSetpoint.EURange</Reference>
    </References>
    <Value>
      <uax:Double>0.0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.SupplyUnits.A.TensionSetpoint.EURange" BrowseName="0:EURange" ParentNodeId="ns=1;s=Winder.SupplyUnits.A.TensionSetpoint" DataType="Range">
    <DisplayName>EURange</DisplayName>
    <Description>the range the value is expected in [its unit]</Description>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.SupplyUnits.A.TensionSetpoint</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject>
        <uax:TypeId>
          <uax:Identifier>i=885</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:Range>
            <uax:Low>0.0392266</uax:Low>
            <uax:High>0.196133</uax:High>
          </uax:Range>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.SupplyUnits.A.TensionSetpoint.EngineeringUnits" BrowseName="0:EngineeringUnits" ParentNodeId="ns=1;s=Winder.SupplyUnits.A.TensionSetpoint" DataType="EUInformation">
    <DisplayName>EngineeringUnits</DisplayName>
    <Description>unit (UNECE code)</Description>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.SupplyUnits.A.TensionSetpoint</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject>
        <uax:TypeId>
          <uax:Identifier>i=888</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:EUInformation>
            <uax:NamespaceUri>http://www.opcfoundation.org/UA/units/un/cefact</uax:NamespaceUri>
            <uax:UnitId>5129559</uax:UnitId>
            <uax:DisplayName>
              <uax:Locale>en</uax:Locale>
              <uax:Text>N</uax:Text>
            </uax:DisplayName>
            <uax:Description>
              <uax:Locale>en</uax:Locale>
              <uax:Text>newton</uax:Text>
            </uax:Description>
          </uax:EUInformation>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.SupplyUnits.A.TensionState" BrowseName="1:TensionState" ParentNodeId="ns=1;s=Winder.SupplyUnits.A" DataType="String">
    <DisplayName>TensionState</DisplayName>
    <Description>unit A tension-control state (OFF, PASSIVE, ACTIVE, RIDE, RIDE_PREP, RIDE_ACTIVE)</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.SupplyUnits.A</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
    <Value>
      <uax:String />
    </Value>
  </UAVariable>
  <UAObject NodeId="ns=1;s=Winder.SupplyUnits.B" BrowseName="1:B" ParentNodeId="ns=1;s=Winder.SupplyUnits">
    <DisplayName>B</DisplayName>
    <Description>B</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.SupplyUnits</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=58</Reference>
      <Reference ReferenceType="HasComponent">ns=1;s=Winder.SupplyUnits.B.TensionState</Reference>
      <Reference ReferenceType="HasComponent">ns=1;s=Winder.SupplyUnits.B.TensionSetpoint</Reference>
      <Reference ReferenceType="HasComponent">ns=1;s=Winder.SupplyUnits.B.Tension</Reference>
      <Reference ReferenceType="HasComponent">ns=1;s=Winder.SupplyUnits.B.LoadCell</Reference>
      <Reference ReferenceType="HasComponent">ns=1;s=Winder.SupplyUnits.B.DancerPosition</Reference>
      <Reference ReferenceType="HasComponent">ns=1;s=Winder.SupplyUnits.B.Brake</Reference>
      <Reference ReferenceType="HasComponent">ns=1;s=Winder.SupplyUnits.B.Coupled</Reference>
      <Reference ReferenceType="HasComponent">ns=1;s=Winder.SupplyUnits.B.Clamp</Reference>
      <Reference ReferenceType="HasComponent">ns=1;s=Winder.SupplyUnits.B.Channel</Reference>
    </References>
  </UAObject>
  <UAVariable NodeId="ns=1;s=Winder.SupplyUnits.B.Brake" BrowseName="1:Brake" ParentNodeId="ns=1;s=Winder.SupplyUnits.B" DataType="Boolean">
    <DisplayName>Brake</DisplayName>
    <Description>unit B supply-spool brake engaged</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.SupplyUnits.B</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
    <Value>
      <uax:Boolean>false</uax:Boolean>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.SupplyUnits.B.Channel" BrowseName="1:Channel" ParentNodeId="ns=1;s=Winder.SupplyUnits.B" DataType="String">
    <DisplayName>Channel</DisplayName>
    <Description>control channel (A or B: load-cell compensation, gains) unit B is wired to through the slip rings and the ride relays</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.SupplyUnits.B</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
    <Value>
      <uax:String />
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.SupplyUnits.B.Clamp" BrowseName="1:Clamp" ParentNodeId="ns=1;s=Winder.SupplyUnits.B" DataType="Int32">
    <DisplayName>Clamp</DisplayName>
    <Description>ride clamp holding unit B (0: none)</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.SupplyUnits.B</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
    <Value>
      <uax:Int32>0</uax:Int32>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.SupplyUnits.B.Coupled" BrowseName="1:Coupled" ParentNodeId="ns=1;s=Winder.SupplyUnits.B" DataType="Boolean">
    <DisplayName>Coupled</DisplayName>
    <Description>unit B on the positioning system</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.SupplyUnits.B</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
    <Value>
      <uax:Boolean>false</uax:Boolean>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.SupplyUnits.B.DancerPosition" BrowseName="1:DancerPosition" ParentNodeId="ns=1;s=Winder.SupplyUnits.B" DataType="Double">
    <DisplayName>DancerPosition</DisplayName>
    <Description>unit B dancer position [m]</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.SupplyUnits.B</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=17570</Reference>
      <Reference ReferenceType="HasProperty">ns=1;s=Winder.SupplyUnits.B.DancerPosition.EngineeringUnits</Reference>
      <Reference ReferenceType="HasProperty">ns=1;s=Winder.SupplyUnits.B.DancerPosition.EURange</Reference>
    </References>
    <Value>
      <uax:Double>0.0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.SupplyUnits.B.DancerPosition.EURange" BrowseName="0:EURange" ParentNodeId="ns=1;s=Winder.SupplyUnits.B.DancerPosition" DataType="Range">
    <DisplayName>EURange</DisplayName>
    <Description>the range the value is expected in [its unit]</Description>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.SupplyUnits.B.DancerPosition</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject>
        <uax:TypeId>
          <uax:Identifier>i=885</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:Range>
            <uax:Low>-0.008</uax:Low>
            <uax:High>0.008</uax:High>
          </uax:Range>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.SupplyUnits.B.DancerPosition.EngineeringUnits" BrowseName="0:EngineeringUnits" ParentNodeId="ns=1;s=Winder.SupplyUnits.B.DancerPosition" DataType="EUInformation">
    <DisplayName>EngineeringUnits</DisplayName>
    <Description>unit (UNECE code)</Description>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.SupplyUnits.B.DancerPosition</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject>
        <uax:TypeId>
          <uax:Identifier>i=888</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:EUInformation>
            <uax:NamespaceUri>http://www.opcfoundation.org/UA/units/un/cefact</uax:NamespaceUri>
            <uax:UnitId>5067858</uax:UnitId>
            <uax:DisplayName>
              <uax:Locale>en</uax:Locale>
              <uax:Text>m</uax:Text>
            </uax:DisplayName>
            <uax:Description>
              <uax:Locale>en</uax:Locale>
              <uax:Text>metre</uax:Text>
            </uax:Description>
          </uax:EUInformation>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.SupplyUnits.B.LoadCell" BrowseName="1:LoadCell" ParentNodeId="ns=1;s=Winder.SupplyUnits.B" DataType="Double">
    <DisplayName>LoadCell</DisplayName>
    <Description>unit B load-cell reading, last sample [N]</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.SupplyUnits.B</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=17570</Reference>
      <Reference ReferenceType="HasProperty">ns=1;s=Winder.SupplyUnits.B.LoadCell.EngineeringUnits</Reference>
      <Reference ReferenceType="HasProperty">ns=1;s=Winder.SupplyUnits.B.LoadCell.EURange</Reference>
    </References>
    <Value>
      <uax:Double>0.0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.SupplyUnits.B.LoadCell.EURange" BrowseName="0:EURange" ParentNodeId="ns=1;s=Winder.SupplyUnits.B.LoadCell" DataType="Range">
    <DisplayName>EURange</DisplayName>
    <Description>the range the value is expected in [its unit]</Description>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.SupplyUnits.B.LoadCell</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject>
        <uax:TypeId>
          <uax:Identifier>i=885</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:Range>
            <uax:Low>-0.980665</uax:Low>
            <uax:High>0.980665</uax:High>
          </uax:Range>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.SupplyUnits.B.LoadCell.EngineeringUnits" BrowseName="0:EngineeringUnits" ParentNodeId="ns=1;s=Winder.SupplyUnits.B.LoadCell" DataType="EUInformation">
    <DisplayName>EngineeringUnits</DisplayName>
    <Description>unit (UNECE code)</Description>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.SupplyUnits.B.LoadCell</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject>
        <uax:TypeId>
          <uax:Identifier>i=888</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:EUInformation>
            <uax:NamespaceUri>http://www.opcfoundation.org/UA/units/un/cefact</uax:NamespaceUri>
            <uax:UnitId>5129559</uax:UnitId>
            <uax:DisplayName>
              <uax:Locale>en</uax:Locale>
              <uax:Text>N</uax:Text>
            </uax:DisplayName>
            <uax:Description>
              <uax:Locale>en</uax:Locale>
              <uax:Text>newton</uax:Text>
            </uax:Description>
          </uax:EUInformation>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.SupplyUnits.B.Tension" BrowseName="1:Tension" ParentNodeId="ns=1;s=Winder.SupplyUnits.B" DataType="Double">
    <DisplayName>Tension</DisplayName>
    <Description>unit B fiber tension at the last safe point [N] (the twin's true tension; a real controller serves its best estimate)</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.SupplyUnits.B</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=17570</Reference>
      <Reference ReferenceType="HasProperty">ns=1;s=Winder.SupplyUnits.B.Tension.EngineeringUnits</Reference>
      <Reference ReferenceType="HasProperty">ns=1;s=Winder.SupplyUnits.B.Tension.EURange</Reference>
    </References>
    <Value>
      <uax:Double>0.0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.SupplyUnits.B.Tension.EURange" BrowseName="0:EURange" ParentNodeId="ns=1;s=Winder.SupplyUnits.B.Tension" DataType="Range">
    <DisplayName>EURange</DisplayName>
    <Description>the range the value is expected in [its unit]</Description>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.SupplyUnits.B.Tension</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject>
        <uax:TypeId>
          <uax:Identifier>i=885</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:Range>
            <uax:Low>0.0</uax:Low>
            <uax:High>0.34323275</uax:High>
          </uax:Range>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.SupplyUnits.B.Tension.EngineeringUnits" BrowseName="0:EngineeringUnits" ParentNodeId="ns=1;s=Winder.SupplyUnits.B.Tension" DataType="EUInformation">
    <DisplayName>EngineeringUnits</DisplayName>
    <Description>unit (UNECE code)</Description>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.SupplyUnits.B.Tension</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject>
        <uax:TypeId>
          <uax:Identifier>i=888</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:EUInformation>
            <uax:NamespaceUri>http://www.opcfoundation.org/UA/units/un/cefact</uax:NamespaceUri>
            <uax:UnitId>5129559</uax:UnitId>
            <uax:DisplayName>
              <uax:Locale>en</uax:Locale>
              <uax:Text>N</uax:Text>
            </uax:DisplayName>
            <uax:Description>
              <uax:Locale>en</uax:Locale>
              <uax:Text>newton</uax:Text>
            </uax:Description>
          </uax:EUInformation>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.SupplyUnits.B.TensionSetpoint" BrowseName="1:TensionSetpoint" ParentNodeId="ns=1;s=Winder.SupplyUnits.B" DataType="Double">
    <DisplayName>TensionSetpoint</DisplayName>
    <Description>unit B fiber tension set point in ACTIVE [N]</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.SupplyUnits.B</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=17570</Reference>
      <Reference ReferenceType="HasProperty">ns=1;s=Winder.SupplyUnits.B.TensionSetpoint.EngineeringUnits</Reference>
      <Reference ReferenceType="HasProperty">ns=1;s=Winder.SupplyUnits.B.TensionSetpoint.EURange</Reference>
    </References>
    <Value>
      <uax:Double>0.0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.SupplyUnits.B.TensionSetpoint.EURange" BrowseName="0:EURange" ParentNodeId="ns=1;s=Winder.SupplyUnits.B.TensionSetpoint" DataType="Range">
    <DisplayName>EURange</DisplayName>
    <Description>the range the value is expected in [its unit]</Description>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.SupplyUnits.B.TensionSetpoint</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject>
        <uax:TypeId>
          <uax:Identifier>i=885</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:Range>
            <uax:Low>0.0392266</uax:Low>
            <uax:High>0.196133</uax:High>
          </uax:Range>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.SupplyUnits.B.TensionSetpoint.EngineeringUnits" BrowseName="0:EngineeringUnits" ParentNodeId="ns=1;s=Winder.SupplyUnits.B.TensionSetpoint" DataType="EUInformation">
    <DisplayName>EngineeringUnits</DisplayName>
    <Description>unit (UNECE code)</Description>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.SupplyUnits.B.TensionSetpoint</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject>
        <uax:TypeId>
          <uax:Identifier>i=888</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:EUInformation>
            <uax:NamespaceUri>http://www.opcfoundation.org/UA/units/un/cefact</uax:NamespaceUri>
            <uax:UnitId>5129559</uax:UnitId>
            <uax:DisplayName>
              <uax:Locale>en</uax:Locale>
              <uax:Text>N</uax:Text>
            </uax:DisplayName>
            <uax:Description>
              <uax:Locale>en</uax:Locale>
              <uax:Text>newton</uax:Text>
            </uax:Description>
          </uax:EUInformation>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.SupplyUnits.B.TensionState" BrowseName="1:TensionState" ParentNodeId="ns=1;s=Winder.SupplyUnits.B" DataType="String">
    <DisplayName>TensionState</DisplayName>
    <Description>unit B tension-control state (OFF, PASSIVE, ACTIVE, RIDE, RIDE_PREP, RIDE_ACTIVE)</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.SupplyUnits.B</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
    <Value>
      <uax:String />
    </Value>
  </UAVariable>
</UANodeSet>
