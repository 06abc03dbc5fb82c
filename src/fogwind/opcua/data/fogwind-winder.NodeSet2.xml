<?xml version='1.0' encoding='utf-8'?>
<UANodeSet xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd" xmlns:xsd="http://www.w3.org/2001/XMLSchema" xmlns="http://opcfoundation.org/UA/2011/03/UANodeSet.xsd">
  <NamespaceUris>
    <Uri>urn:fogwind:winder</Uri>
  </NamespaceUris>
  <Aliases>
    <Alias Alias="Boolean">i=1</Alias>
    <Alias Alias="Int32">i=6</Alias>
    <Alias Alias="UInt32">i=7</Alias>
    <Alias Alias="Double">i=11</Alias>
    <Alias Alias="String">i=12</Alias>
    <Alias Alias="Organizes">i=35</Alias>
    <Alias Alias="HasModellingRule">i=37</Alias>
    <Alias Alias="HasTypeDefinition">i=40</Alias>
    <Alias Alias="HasSubtype">i=45</Alias>
    <Alias Alias="HasProperty">i=46</Alias>
    <Alias Alias="HasComponent">i=47</Alias>
    <Alias Alias="Argument">i=296</Alias>
  </Aliases>
  <UAObject NodeId="ns=1;s=Winder" BrowseName="1:Winder" ParentNodeId="i=85">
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
    </References>
  </UAObject>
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
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.Identification.Model" BrowseName="1:Model" ParentNodeId="ns=1;s=Winder.Identification" DataType="String">
    <DisplayName>Model</DisplayName>
    <Description>OPC 40001 identification: Model</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.Identification</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.Identification.SerialNumber" BrowseName="1:SerialNumber" ParentNodeId="ns=1;s=Winder.Identification" DataType="String">
    <DisplayName>SerialNumber</DisplayName>
    <Description>OPC 40001 identification: SerialNumber</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.Identification</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.Identification.ProductInstanceUri" BrowseName="1:ProductInstanceUri" ParentNodeId="ns=1;s=Winder.Identification" DataType="String">
    <DisplayName>ProductInstanceUri</DisplayName>
    <Description>OPC 40001 identification: ProductInstanceUri</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.Identification</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.Identification.SoftwareRevision" BrowseName="1:SoftwareRevision" ParentNodeId="ns=1;s=Winder.Identification" DataType="String">
    <DisplayName>SoftwareRevision</DisplayName>
    <Description>OPC 40001 identification: SoftwareRevision</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.Identification</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.Identification.ModelVersion" BrowseName="1:ModelVersion" ParentNodeId="ns=1;s=Winder.Identification" DataType="String">
    <DisplayName>ModelVersion</DisplayName>
    <Description>version of this information model (a client refuses another)</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.Identification</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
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
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.MachineTime" BrowseName="1:MachineTime" ParentNodeId="ns=1;s=Winder" DataType="Double">
    <DisplayName>MachineTime</DisplayName>
    <Description>machine time since the controller started [s] (unit: s)</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.Powered" BrowseName="1:Powered" ParentNodeId="ns=1;s=Winder" DataType="Boolean">
    <DisplayName>Powered</DisplayName>
    <Description>the machine's DIO start-up is done</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.Fault" BrowseName="1:Fault" ParentNodeId="ns=1;s=Winder" DataType="String">
    <DisplayName>Fault</DisplayName>
    <Description>the fault holding the machine in its safe state ("": none)</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.FaultKind" BrowseName="1:FaultKind" ParentNodeId="ns=1;s=Winder" DataType="String">
    <DisplayName>FaultKind</DisplayName>
    <Description>that fault's kind (fiber_break, emergency_stop, ...; "": none)</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.FaultTarget" BrowseName="1:FaultTarget" ParentNodeId="ns=1;s=Winder" DataType="String">
    <DisplayName>FaultTarget</DisplayName>
    <Description>the unit or axis that fault struck ("": none or the machine)</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.EmergencyStop" BrowseName="1:EmergencyStop" ParentNodeId="ns=1;s=Winder" DataType="Boolean">
    <DisplayName>EmergencyStop</DisplayName>
    <Description>the emergency stop is active (ClearFaults releases it)</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.Held" BrowseName="1:Held" ParentNodeId="ns=1;s=Winder" DataType="Boolean">
    <DisplayName>Held</DisplayName>
    <Description>a running wind is held at a safe point, waiting for ResumeHold</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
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
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.MachineConfiguration.Version" BrowseName="1:Version" ParentNodeId="ns=1;s=Winder.MachineConfiguration" DataType="String">
    <DisplayName>Version</DisplayName>
    <Description>that file's version: the SHA-256 of its text (hex); a host refuses a configuration whose text does not hash to it</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.MachineConfiguration</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
  </UAVariable>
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
  <UAVariable NodeId="ns=1;s=Winder.Axes.X.Position" BrowseName="1:Position" ParentNodeId="ns=1;s=Winder.Axes.X" DataType="Double">
    <DisplayName>Position</DisplayName>
    <Description>axis x position (encoder) [m] (unit: m)</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.Axes.X</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.Axes.X.Homed" BrowseName="1:Homed" ParentNodeId="ns=1;s=Winder.Axes.X" DataType="Boolean">
    <DisplayName>Homed</DisplayName>
    <Description>axis x homed since power-on</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.Axes.X</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.Axes.X.Enabled" BrowseName="1:Enabled" ParentNodeId="ns=1;s=Winder.Axes.X" DataType="Boolean">
    <DisplayName>Enabled</DisplayName>
    <Description>axis x drive enabled</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.Axes.X</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.Axes.X.Fault" BrowseName="1:Fault" ParentNodeId="ns=1;s=Winder.Axes.X" DataType="Boolean">
    <DisplayName>Fault</DisplayName>
    <Description>axis x drive faulted</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.Axes.X</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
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
  <UAVariable NodeId="ns=1;s=Winder.Axes.Y.Position" BrowseName="1:Position" ParentNodeId="ns=1;s=Winder.Axes.Y" DataType="Double">
    <DisplayName>Position</DisplayName>
    <Description>axis y position (encoder) [m] (unit: m)</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.Axes.Y</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.Axes.Y.Homed" BrowseName="1:Homed" ParentNodeId="ns=1;s=Winder.Axes.Y" DataType="Boolean">
    <DisplayName>Homed</DisplayName>
    <Description>axis y homed since power-on</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.Axes.Y</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.Axes.Y.Enabled" BrowseName="1:Enabled" ParentNodeId="ns=1;s=Winder.Axes.Y" DataType="Boolean">
    <DisplayName>Enabled</DisplayName>
    <Description>axis y drive enabled</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.Axes.Y</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.Axes.Y.Fault" BrowseName="1:Fault" ParentNodeId="ns=1;s=Winder.Axes.Y" DataType="Boolean">
    <DisplayName>Fault</DisplayName>
    <Description>axis y drive faulted</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.Axes.Y</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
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
  <UAVariable NodeId="ns=1;s=Winder.Axes.Z.Position" BrowseName="1:Position" ParentNodeId="ns=1;s=Winder.Axes.Z" DataType="Double">
    <DisplayName>Position</DisplayName>
    <Description>axis z position (encoder) [m] (unit: m)</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.Axes.Z</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.Axes.Z.Homed" BrowseName="1:Homed" ParentNodeId="ns=1;s=Winder.Axes.Z" DataType="Boolean">
    <DisplayName>Homed</DisplayName>
    <Description>axis z homed since power-on</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.Axes.Z</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.Axes.Z.Enabled" BrowseName="1:Enabled" ParentNodeId="ns=1;s=Winder.Axes.Z" DataType="Boolean">
    <DisplayName>Enabled</DisplayName>
    <Description>axis z drive enabled</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.Axes.Z</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.Axes.Z.Fault" BrowseName="1:Fault" ParentNodeId="ns=1;s=Winder.Axes.Z" DataType="Boolean">
    <DisplayName>Fault</DisplayName>
    <Description>axis z drive faulted</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.Axes.Z</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
  </UAVariable>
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
  <UAVariable NodeId="ns=1;s=Winder.Axes.A.Position" BrowseName="1:Position" ParentNodeId="ns=1;s=Winder.Axes.A" DataType="Double">
    <DisplayName>Position</DisplayName>
    <Description>axis a position (encoder) [rad] (unit: rad)</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.Axes.A</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.Axes.A.Homed" BrowseName="1:Homed" ParentNodeId="ns=1;s=Winder.Axes.A" DataType="Boolean">
    <DisplayName>Homed</DisplayName>
    <Description>axis a homed since power-on</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.Axes.A</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.Axes.A.Enabled" BrowseName="1:Enabled" ParentNodeId="ns=1;s=Winder.Axes.A" DataType="Boolean">
    <DisplayName>Enabled</DisplayName>
    <Description>axis a drive enabled</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.Axes.A</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.Axes.A.Fault" BrowseName="1:Fault" ParentNodeId="ns=1;s=Winder.Axes.A" DataType="Boolean">
    <DisplayName>Fault</DisplayName>
    <Description>axis a drive faulted</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.Axes.A</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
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
  <UAVariable NodeId="ns=1;s=Winder.Axes.B.Position" BrowseName="1:Position" ParentNodeId="ns=1;s=Winder.Axes.B" DataType="Double">
    <DisplayName>Position</DisplayName>
    <Description>axis b position (encoder) [rad] (unit: rad)</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.Axes.B</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.Axes.B.Homed" BrowseName="1:Homed" ParentNodeId="ns=1;s=Winder.Axes.B" DataType="Boolean">
    <DisplayName>Homed</DisplayName>
    <Description>axis b homed since power-on</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.Axes.B</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.Axes.B.Enabled" BrowseName="1:Enabled" ParentNodeId="ns=1;s=Winder.Axes.B" DataType="Boolean">
    <DisplayName>Enabled</DisplayName>
    <Description>axis b drive enabled</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.Axes.B</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.Axes.B.Fault" BrowseName="1:Fault" ParentNodeId="ns=1;s=Winder.Axes.B" DataType="Boolean">
    <DisplayName>Fault</DisplayName>
    <Description>axis b drive faulted</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.Axes.B</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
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
  <UAVariable NodeId="ns=1;s=Winder.SupplyUnits.A.TensionState" BrowseName="1:TensionState" ParentNodeId="ns=1;s=Winder.SupplyUnits.A" DataType="String">
    <DisplayName>TensionState</DisplayName>
    <Description>unit A tension-control state (OFF, PASSIVE, ACTIVE, RIDE, RIDE_PREP, RIDE_ACTIVE)</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.SupplyUnits.A</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.SupplyUnits.A.TensionSetpoint" BrowseName="1:TensionSetpoint" ParentNodeId="ns=1;s=Winder.SupplyUnits.A" DataType="Double">
    <DisplayName>TensionSetpoint</DisplayName>
    <Description>unit A fiber tension set point in ACTIVE [N] (unit: N)</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.SupplyUnits.A</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.SupplyUnits.A.Tension" BrowseName="1:Tension" ParentNodeId="ns=1;s=Winder.SupplyUnits.A" DataType="Double">
    <DisplayName>Tension</DisplayName>
    <Description>unit A fiber tension at the last safe point [N] (the twin's true tension; a real controller serves its best estimate) (unit: N)</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.SupplyUnits.A</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.SupplyUnits.A.LoadCell" BrowseName="1:LoadCell" ParentNodeId="ns=1;s=Winder.SupplyUnits.A" DataType="Double">
    <DisplayName>LoadCell</DisplayName>
    <Description>unit A load-cell reading, last sample [N] (unit: N)</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.SupplyUnits.A</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.SupplyUnits.A.DancerPosition" BrowseName="1:DancerPosition" ParentNodeId="ns=1;s=Winder.SupplyUnits.A" DataType="Double">
    <DisplayName>DancerPosition</DisplayName>
    <Description>unit A dancer position [m] (unit: m)</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.SupplyUnits.A</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.SupplyUnits.A.Brake" BrowseName="1:Brake" ParentNodeId="ns=1;s=Winder.SupplyUnits.A" DataType="Boolean">
    <DisplayName>Brake</DisplayName>
    <Description>unit A supply-spool brake engaged</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.SupplyUnits.A</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.SupplyUnits.A.Coupled" BrowseName="1:Coupled" ParentNodeId="ns=1;s=Winder.SupplyUnits.A" DataType="Boolean">
    <DisplayName>Coupled</DisplayName>
    <Description>unit A on the positioning system</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.SupplyUnits.A</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.SupplyUnits.A.Clamp" BrowseName="1:Clamp" ParentNodeId="ns=1;s=Winder.SupplyUnits.A" DataType="Int32">
    <DisplayName>Clamp</DisplayName>
    <Description>ride clamp holding unit A (0: none)</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.SupplyUnits.A</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.SupplyUnits.A.Channel" BrowseName="1:Channel" ParentNodeId="ns=1;s=Winder.SupplyUnits.A" DataType="String">
    <DisplayName>Channel</DisplayName>
    <Description>control channel (A or B: load-cell compensation, gains) unit A is wired to through the slip rings and the ride relays</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.SupplyUnits.A</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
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
  <UAVariable NodeId="ns=1;s=Winder.SupplyUnits.B.TensionState" BrowseName="1:TensionState" ParentNodeId="ns=1;s=Winder.SupplyUnits.B" DataType="String">
    <DisplayName>TensionState</DisplayName>
    <Description>unit B tension-control state (OFF, PASSIVE, ACTIVE, RIDE, RIDE_PREP, RIDE_ACTIVE)</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.SupplyUnits.B</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.SupplyUnits.B.TensionSetpoint" BrowseName="1:TensionSetpoint" ParentNodeId="ns=1;s=Winder.SupplyUnits.B" DataType="Double">
    <DisplayName>TensionSetpoint</DisplayName>
    <Description>unit B fiber tension set point in ACTIVE [N] (unit: N)</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.SupplyUnits.B</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.SupplyUnits.B.Tension" BrowseName="1:Tension" ParentNodeId="ns=1;s=Winder.SupplyUnits.B" DataType="Double">
    <DisplayName>Tension</DisplayName>
    <Description>unit B fiber tension at the last safe point [N] (the twin's true tension; a real controller serves its best estimate) (unit: N)</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.SupplyUnits.B</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.SupplyUnits.B.LoadCell" BrowseName="1:LoadCell" ParentNodeId="ns=1;s=Winder.SupplyUnits.B" DataType="Double">
    <DisplayName>LoadCell</DisplayName>
    <Description>unit B load-cell reading, last sample [N] (unit: N)</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.SupplyUnits.B</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.SupplyUnits.B.DancerPosition" BrowseName="1:DancerPosition" ParentNodeId="ns=1;s=Winder.SupplyUnits.B" DataType="Double">
    <DisplayName>DancerPosition</DisplayName>
    <Description>unit B dancer position [m] (unit: m)</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.SupplyUnits.B</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.SupplyUnits.B.Brake" BrowseName="1:Brake" ParentNodeId="ns=1;s=Winder.SupplyUnits.B" DataType="Boolean">
    <DisplayName>Brake</DisplayName>
    <Description>unit B supply-spool brake engaged</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.SupplyUnits.B</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.SupplyUnits.B.Coupled" BrowseName="1:Coupled" ParentNodeId="ns=1;s=Winder.SupplyUnits.B" DataType="Boolean">
    <DisplayName>Coupled</DisplayName>
    <Description>unit B on the positioning system</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.SupplyUnits.B</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.SupplyUnits.B.Clamp" BrowseName="1:Clamp" ParentNodeId="ns=1;s=Winder.SupplyUnits.B" DataType="Int32">
    <DisplayName>Clamp</DisplayName>
    <Description>ride clamp holding unit B (0: none)</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.SupplyUnits.B</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.SupplyUnits.B.Channel" BrowseName="1:Channel" ParentNodeId="ns=1;s=Winder.SupplyUnits.B" DataType="String">
    <DisplayName>Channel</DisplayName>
    <Description>control channel (A or B: load-cell compensation, gains) unit B is wired to through the slip rings and the ride relays</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.SupplyUnits.B</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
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
    <Description>main-shaft angle, wrapped to [0, 2 pi) [rad] (unit: rad)</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.MainShaft</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.MainShaft.Speed" BrowseName="1:Speed" ParentNodeId="ns=1;s=Winder.MainShaft" DataType="Double">
    <DisplayName>Speed</DisplayName>
    <Description>main-shaft speed, winding sense positive [rad/s] (unit: rad/s)</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.MainShaft</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.MainShaft.CoilBuild" BrowseName="1:CoilBuild" ParentNodeId="ns=1;s=Winder.MainShaft" DataType="Double">
    <DisplayName>CoilBuild</DisplayName>
    <Description>radial build of the coil on the hub [m] (unit: m)</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.MainShaft</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.MainShaft.HubRadius" BrowseName="1:HubRadius" ParentNodeId="ns=1;s=Winder.MainShaft" DataType="Double">
    <DisplayName>HubRadius</DisplayName>
    <Description>product spool's hub radius [m] (unit: m)</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.MainShaft</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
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
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.RideClamps.Clamp1.Unit" BrowseName="1:Unit" ParentNodeId="ns=1;s=Winder.RideClamps.Clamp1" DataType="String">
    <DisplayName>Unit</DisplayName>
    <Description>unit held by ride clamp 1 ("": none)</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.RideClamps.Clamp1</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.RideClamps.Clamp1.Detected" BrowseName="1:Detected" ParentNodeId="ns=1;s=Winder.RideClamps.Clamp1" DataType="Boolean">
    <DisplayName>Detected</DisplayName>
    <Description>ride clamp 1's presence detection sees a unit</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.RideClamps.Clamp1</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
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
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.RideClamps.Clamp2.Unit" BrowseName="1:Unit" ParentNodeId="ns=1;s=Winder.RideClamps.Clamp2" DataType="String">
    <DisplayName>Unit</DisplayName>
    <Description>unit held by ride clamp 2 ("": none)</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.RideClamps.Clamp2</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.RideClamps.Clamp2.Detected" BrowseName="1:Detected" ParentNodeId="ns=1;s=Winder.RideClamps.Clamp2" DataType="Boolean">
    <DisplayName>Detected</DisplayName>
    <Description>ride clamp 2's presence detection sees a unit</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.RideClamps.Clamp2</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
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
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.Events.LastSignalSequence" BrowseName="1:LastSignalSequence" ParentNodeId="ns=1;s=Winder.Events" DataType="UInt32">
    <DisplayName>LastSignalSequence</DisplayName>
    <Description>Sequence of the last SignalBlock emitted (0: none yet)</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.Events</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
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
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.Heartbeat.Timeout" BrowseName="1:Timeout" ParentNodeId="ns=1;s=Winder.Heartbeat" DataType="Double">
    <DisplayName>Timeout</DisplayName>
    <Description>the watchdog's timeout [s] (unit: s)</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.Heartbeat</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=Winder.Heartbeat.Tripped" BrowseName="1:Tripped" ParentNodeId="ns=1;s=Winder.Heartbeat" DataType="Boolean">
    <DisplayName>Tripped</DisplayName>
    <Description>the watchdog tripped: the machine was brought to its safe state (shaft stopped, units OFF, brakes on); cleared when the heartbeat comes back</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.Heartbeat</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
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
      <Reference ReferenceType="HasProperty">ns=1;i=1</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=2</Reference>
    </References>
  </UAMethod>
  <UAVariable NodeId="ns=1;i=1" BrowseName="0:InputArguments" ParentNodeId="ns=1;s=Winder.Commands.Checkpoint" ValueRank="0" DataType="Argument">
    <DisplayName>InputArguments</DisplayName>
    <Description>InputArguments</Description>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.Commands.Checkpoint</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=2" BrowseName="0:OutputArguments" ParentNodeId="ns=1;s=Winder.Commands.Checkpoint" ValueRank="0" DataType="Argument">
    <DisplayName>OutputArguments</DisplayName>
    <Description>OutputArguments</Description>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.Commands.Checkpoint</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
  </UAVariable>
  <UAMethod NodeId="ns=1;s=Winder.Commands.Clamp" BrowseName="1:Clamp" ParentNodeId="ns=1;s=Winder.Commands">
    <DisplayName>Clamp</DisplayName>
    <Description>Close the ride clamp ``unit`` is docked at (``ride``: 1 or 2 expected, refused if
it is docked at the other; None: whichever).</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.Commands</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=3</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=4</Reference>
    </References>
  </UAMethod>
  <UAVariable NodeId="ns=1;i=3" BrowseName="0:InputArguments" ParentNodeId="ns=1;s=Winder.Commands.Clamp" ValueRank="0" DataType="Argument">
    <DisplayName>InputArguments</DisplayName>
    <Description>InputArguments</Description>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.Commands.Clamp</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=4" BrowseName="0:OutputArguments" ParentNodeId="ns=1;s=Winder.Commands.Clamp" ValueRank="0" DataType="Argument">
    <DisplayName>OutputArguments</DisplayName>
    <Description>OutputArguments</Description>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.Commands.Clamp</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
  </UAVariable>
  <UAMethod NodeId="ns=1;s=Winder.Commands.Couple" BrowseName="1:Couple" ParentNodeId="ns=1;s=Winder.Commands">
    <DisplayName>Couple</DisplayName>
    <Description>Couple the positioning system to ``unit``, mechanically and electrically.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.Commands</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=5</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6</Reference>
    </References>
  </UAMethod>
  <UAVariable NodeId="ns=1;i=5" BrowseName="0:InputArguments" ParentNodeId="ns=1;s=Winder.Commands.Couple" ValueRank="0" DataType="Argument">
    <DisplayName>InputArguments</DisplayName>
    <Description>InputArguments</Description>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.Commands.Couple</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6" BrowseName="0:OutputArguments" ParentNodeId="ns=1;s=Winder.Commands.Couple" ValueRank="0" DataType="Argument">
    <DisplayName>OutputArguments</DisplayName>
    <Description>OutputArguments</Description>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.Commands.Couple</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
  </UAVariable>
  <UAMethod NodeId="ns=1;s=Winder.Commands.Decouple" BrowseName="1:Decouple" ParentNodeId="ns=1;s=Winder.Commands">
    <DisplayName>Decouple</DisplayName>
    <Description>Decouple the positioning system from ``unit`` (it must be clamped).</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.Commands</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=7</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=8</Reference>
    </References>
  </UAMethod>
  <UAVariable NodeId="ns=1;i=7" BrowseName="0:InputArguments" ParentNodeId="ns=1;s=Winder.Commands.Decouple" ValueRank="0" DataType="Argument">
    <DisplayName>InputArguments</DisplayName>
    <Description>InputArguments</Description>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.Commands.Decouple</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=8" BrowseName="0:OutputArguments" ParentNodeId="ns=1;s=Winder.Commands.Decouple" ValueRank="0" DataType="Argument">
    <DisplayName>OutputArguments</DisplayName>
    <Description>OutputArguments</Description>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.Commands.Decouple</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
  </UAVariable>
  <UAMethod NodeId="ns=1;s=Winder.Commands.Dwell" BrowseName="1:Dwell" ParentNodeId="ns=1;s=Winder.Commands">
    <DisplayName>Dwell</DisplayName>
    <Description>Hold everything as it is for ``time`` [s, &gt;= 0] (a turning shaft keeps turning).</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.Commands</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=9</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=10</Reference>
    </References>
  </UAMethod>
  <UAVariable NodeId="ns=1;i=9" BrowseName="0:InputArguments" ParentNodeId="ns=1;s=Winder.Commands.Dwell" ValueRank="0" DataType="Argument">
    <DisplayName>InputArguments</DisplayName>
    <Description>InputArguments</Description>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.Commands.Dwell</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=10" BrowseName="0:OutputArguments" ParentNodeId="ns=1;s=Winder.Commands.Dwell" ValueRank="0" DataType="Argument">
    <DisplayName>OutputArguments</DisplayName>
    <Description>OutputArguments</Description>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.Commands.Dwell</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
  </UAVariable>
  <UAMethod NodeId="ns=1;s=Winder.Commands.Home" BrowseName="1:Home" ParentNodeId="ns=1;s=Winder.Commands">
    <DisplayName>Home</DisplayName>
    <Description>Home ``axes``: ``"all"`` (``None`` means all) or one of ``x``, ``y``, ``z``, ``a``,
``b``: drive to the home switches and zero the encoders (no motion before homing).</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.Commands</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=11</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=12</Reference>
    </References>
  </UAMethod>
  <UAVariable NodeId="ns=1;i=11" BrowseName="0:InputArguments" ParentNodeId="ns=1;s=Winder.Commands.Home" ValueRank="0" DataType="Argument">
    <DisplayName>InputArguments</DisplayName>
    <Description>InputArguments</Description>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.Commands.Home</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=12" BrowseName="0:OutputArguments" ParentNodeId="ns=1;s=Winder.Commands.Home" ValueRank="0" DataType="Argument">
    <DisplayName>OutputArguments</DisplayName>
    <Description>OutputArguments</Description>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.Commands.Home</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
  </UAVariable>
  <UAMethod NodeId="ns=1;s=Winder.Commands.InjectFault" BrowseName="1:InjectFault" ParentNodeId="ns=1;s=Winder.Commands">
    <DisplayName>InjectFault</DisplayName>
    <Description>Schedule a fault (:data:`fogwind.vocabulary.FAULT_KINDS`) on ``unit`` (unit faults;
None: the paying unit, ``detection_lost``: the riding one) or ``axis``
(``axis_drive_fault``; None: x). It strikes while the machine next advances; the
call then raises :class:`MachineFault` once the machine is safe.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.Commands</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=13</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=14</Reference>
    </References>
  </UAMethod>
  <UAVariable NodeId="ns=1;i=13" BrowseName="0:InputArguments" ParentNodeId="ns=1;s=Winder.Commands.InjectFault" ValueRank="0" DataType="Argument">
    <DisplayName>InputArguments</DisplayName>
    <Description>InputArguments</Description>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.Commands.InjectFault</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=14" BrowseName="0:OutputArguments" ParentNodeId="ns=1;s=Winder.Commands.InjectFault" ValueRank="0" DataType="Argument">
    <DisplayName>OutputArguments</DisplayName>
    <Description>OutputArguments</Description>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.Commands.InjectFault</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
  </UAVariable>
  <UAMethod NodeId="ns=1;s=Winder.Commands.Move" BrowseName="1:Move" ParentNodeId="ns=1;s=Winder.Commands">
    <DisplayName>Move</DisplayName>
    <Description>Coordinated absolute move of the named axes: ``x``, ``y``, ``z`` [m], ``a``, ``b``
[rad] (signs: module docstring); ``None`` leaves an axis where it is.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.Commands</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=15</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=16</Reference>
    </References>
  </UAMethod>
  <UAVariable NodeId="ns=1;i=15" BrowseName="0:InputArguments" ParentNodeId="ns=1;s=Winder.Commands.Move" ValueRank="0" DataType="Argument">
    <DisplayName>InputArguments</DisplayName>
    <Description>InputArguments</Description>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.Commands.Move</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=16" BrowseName="0:OutputArguments" ParentNodeId="ns=1;s=Winder.Commands.Move" ValueRank="0" DataType="Argument">
    <DisplayName>OutputArguments</DisplayName>
    <Description>OutputArguments</Description>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.Commands.Move</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
  </UAVariable>
  <UAMethod NodeId="ns=1;s=Winder.Commands.Position" BrowseName="1:Position" ParentNodeId="ns=1;s=Winder.Commands">
    <DisplayName>Position</DisplayName>
    <Description>Carry (or reach) supply unit ``unit`` (``"A"``/``"B"``) to ``pose``: ``"payout"``
(its guide wheel at the product spool) or ``"ride"`` (at its ride clamp, at the
present clamping height), round the shaft on a checked path.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.Commands</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=17</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=18</Reference>
    </References>
  </UAMethod>
  <UAVariable NodeId="ns=1;i=17" BrowseName="0:InputArguments" ParentNodeId="ns=1;s=Winder.Commands.Position" ValueRank="0" DataType="Argument">
    <DisplayName>InputArguments</DisplayName>
    <Description>InputArguments</Description>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.Commands.Position</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=18" BrowseName="0:OutputArguments" ParentNodeId="ns=1;s=Winder.Commands.Position" ValueRank="0" DataType="Argument">
    <DisplayName>OutputArguments</DisplayName>
    <Description>OutputArguments</Description>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.Commands.Position</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
  </UAVariable>
  <UAMethod NodeId="ns=1;s=Winder.Commands.SafeStop" BrowseName="1:SafeStop" ParentNodeId="ns=1;s=Winder.Commands">
    <DisplayName>SafeStop</DisplayName>
    <Description>Abort: stop the shaft under control, both units OFF with their bias, brakes on,
axes still. ``reason``: what the operator or the interpreter gave.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.Commands</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=19</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=20</Reference>
    </References>
  </UAMethod>
  <UAVariable NodeId="ns=1;i=19" BrowseName="0:InputArguments" ParentNodeId="ns=1;s=Winder.Commands.SafeStop" ValueRank="0" DataType="Argument">
    <DisplayName>InputArguments</DisplayName>
    <Description>InputArguments</Description>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.Commands.SafeStop</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=20" BrowseName="0:OutputArguments" ParentNodeId="ns=1;s=Winder.Commands.SafeStop" ValueRank="0" DataType="Argument">
    <DisplayName>OutputArguments</DisplayName>
    <Description>OutputArguments</Description>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.Commands.SafeStop</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
  </UAVariable>
  <UAMethod NodeId="ns=1;s=Winder.Commands.SetAcceleration" BrowseName="1:SetAcceleration" ParentNodeId="ns=1;s=Winder.Commands">
    <DisplayName>SetAcceleration</DisplayName>
    <Description>Main-shaft acceleration (and deceleration) limit [rad/s^2, &gt; 0].</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.Commands</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=21</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=22</Reference>
    </References>
  </UAMethod>
  <UAVariable NodeId="ns=1;i=21" BrowseName="0:InputArguments" ParentNodeId="ns=1;s=Winder.Commands.SetAcceleration" ValueRank="0" DataType="Argument">
    <DisplayName>InputArguments</DisplayName>
    <Description>InputArguments</Description>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.Commands.SetAcceleration</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=22" BrowseName="0:OutputArguments" ParentNodeId="ns=1;s=Winder.Commands.SetAcceleration" ValueRank="0" DataType="Argument">
    <DisplayName>OutputArguments</DisplayName>
    <Description>OutputArguments</Description>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.Commands.SetAcceleration</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
  </UAVariable>
  <UAMethod NodeId="ns=1;s=Winder.Commands.SetBrake" BrowseName="1:SetBrake" ParentNodeId="ns=1;s=Winder.Commands">
    <DisplayName>SetBrake</DisplayName>
    <Description>Engage (True) or release (False) the supply-spool brake of ``unit``.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.Commands</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=23</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=24</Reference>
    </References>
  </UAMethod>
  <UAVariable NodeId="ns=1;i=23" BrowseName="0:InputArguments" ParentNodeId="ns=1;s=Winder.Commands.SetBrake" ValueRank="0" DataType="Argument">
    <DisplayName>InputArguments</DisplayName>
    <Description>InputArguments</Description>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.Commands.SetBrake</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=24" BrowseName="0:OutputArguments" ParentNodeId="ns=1;s=Winder.Commands.SetBrake" ValueRank="0" DataType="Argument">
    <DisplayName>OutputArguments</DisplayName>
    <Description>OutputArguments</Description>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.Commands.SetBrake</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
  </UAVariable>
  <UAMethod NodeId="ns=1;s=Winder.Commands.SetController" BrowseName="1:SetController" ParentNodeId="ns=1;s=Winder.Commands">
    <DisplayName>SetController</DisplayName>
    <Description>Run controller set ``name`` on ``unit`` from now on (the unit model's
``[controllers.NAME]``, or ``thesis_pid``: its base ``[controller]``), its tension and
dancer position kept. Refused (:class:`MachineRefusal`) while ``unit`` is ACTIVE.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.Commands</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=25</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=26</Reference>
    </References>
  </UAMethod>
  <UAVariable NodeId="ns=1;i=25" BrowseName="0:InputArguments" ParentNodeId="ns=1;s=Winder.Commands.SetController" ValueRank="0" DataType="Argument">
    <DisplayName>InputArguments</DisplayName>
    <Description>InputArguments</Description>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.Commands.SetController</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=26" BrowseName="0:OutputArguments" ParentNodeId="ns=1;s=Winder.Commands.SetController" ValueRank="0" DataType="Argument">
    <DisplayName>OutputArguments</DisplayName>
    <Description>OutputArguments</Description>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.Commands.SetController</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
  </UAVariable>
  <UAMethod NodeId="ns=1;s=Winder.Commands.SetFeedforward" BrowseName="1:SetFeedforward" ParentNodeId="ns=1;s=Winder.Commands">
    <DisplayName>SetFeedforward</DisplayName>
    <Description>Switch the tension feedforward of ``unit`` on (True) or off (False): loop 1 adds the
fiber-acceleration term its controller set's ``feedforward.source`` names.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.Commands</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=27</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=28</Reference>
    </References>
  </UAMethod>
  <UAVariable NodeId="ns=1;i=27" BrowseName="0:InputArguments" ParentNodeId="ns=1;s=Winder.Commands.SetFeedforward" ValueRank="0" DataType="Argument">
    <DisplayName>InputArguments</DisplayName>
    <Description>InputArguments</Description>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.Commands.SetFeedforward</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=28" BrowseName="0:OutputArguments" ParentNodeId="ns=1;s=Winder.Commands.SetFeedforward" ValueRank="0" DataType="Argument">
    <DisplayName>OutputArguments</DisplayName>
    <Description>OutputArguments</Description>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.Commands.SetFeedforward</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
  </UAVariable>
  <UAMethod NodeId="ns=1;s=Winder.Commands.SetGains" BrowseName="1:SetGains" ParentNodeId="ns=1;s=Winder.Commands">
    <DisplayName>SetGains</DisplayName>
    <Description>Loop-2 PID gains of ``unit`` (load-cell tension [N] -&gt; dancer force [N]: ``kp``
dimensionless, ``ki`` [1/s], ``kd`` [s]; all &gt;= 0; None keeps the value in force).</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.Commands</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=29</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=30</Reference>
    </References>
  </UAMethod>
  <UAVariable NodeId="ns=1;i=29" BrowseName="0:InputArguments" ParentNodeId="ns=1;s=Winder.Commands.SetGains" ValueRank="0" DataType="Argument">
    <DisplayName>InputArguments</DisplayName>
    <Description>InputArguments</Description>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.Commands.SetGains</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=30" BrowseName="0:OutputArguments" ParentNodeId="ns=1;s=Winder.Commands.SetGains" ValueRank="0" DataType="Argument">
    <DisplayName>OutputArguments</DisplayName>
    <Description>OutputArguments</Description>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.Commands.SetGains</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
  </UAVariable>
  <UAMethod NodeId="ns=1;s=Winder.Commands.SetJogZone" BrowseName="1:SetJogZone" ParentNodeId="ns=1;s=Winder.Commands">
    <DisplayName>SetJogZone</DisplayName>
    <Description>Width of the jog zone [rad], from shaft angle 0 in the winding sense.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.Commands</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=31</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=32</Reference>
    </References>
  </UAMethod>
  <UAVariable NodeId="ns=1;i=31" BrowseName="0:InputArguments" ParentNodeId="ns=1;s=Winder.Commands.SetJogZone" ValueRank="0" DataType="Argument">
    <DisplayName>InputArguments</DisplayName>
    <Description>InputArguments</Description>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.Commands.SetJogZone</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=32" BrowseName="0:OutputArguments" ParentNodeId="ns=1;s=Winder.Commands.SetJogZone" ValueRank="0" DataType="Argument">
    <DisplayName>OutputArguments</DisplayName>
    <Description>OutputArguments</Description>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.Commands.SetJogZone</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
  </UAVariable>
  <UAMethod NodeId="ns=1;s=Winder.Commands.SetSlowZoneSpeed" BrowseName="1:SetSlowZoneSpeed" ParentNodeId="ns=1;s=Winder.Commands">
    <DisplayName>SetSlowZoneSpeed</DisplayName>
    <Description>Main-shaft speed inside the jog zone [rad/s, &gt; 0]; a zone slower than the winding
speed is slowed through, once per revolution.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.Commands</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=33</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=34</Reference>
    </References>
  </UAMethod>
  <UAVariable NodeId="ns=1;i=33" BrowseName="0:InputArguments" ParentNodeId="ns=1;s=Winder.Commands.SetSlowZoneSpeed" ValueRank="0" DataType="Argument">
    <DisplayName>InputArguments</DisplayName>
    <Description>InputArguments</Description>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.Commands.SetSlowZoneSpeed</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=34" BrowseName="0:OutputArguments" ParentNodeId="ns=1;s=Winder.Commands.SetSlowZoneSpeed" ValueRank="0" DataType="Argument">
    <DisplayName>OutputArguments</DisplayName>
    <Description>OutputArguments</Description>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.Commands.SetSlowZoneSpeed</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
  </UAVariable>
  <UAMethod NodeId="ns=1;s=Winder.Commands.SetSpool" BrowseName="1:SetSpool" ParentNodeId="ns=1;s=Winder.Commands">
    <DisplayName>SetSpool</DisplayName>
    <Description>Mount the coil's product spool: winding-surface (hub) radius, flange height above
it and winding width between the flanges [m] (None: the machine spool's). The spool
is centred on x = 0.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.Commands</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=35</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=36</Reference>
    </References>
  </UAMethod>
  <UAVariable NodeId="ns=1;i=35" BrowseName="0:InputArguments" ParentNodeId="ns=1;s=Winder.Commands.SetSpool" ValueRank="0" DataType="Argument">
    <DisplayName>InputArguments</DisplayName>
    <Description>InputArguments</Description>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.Commands.SetSpool</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=36" BrowseName="0:OutputArguments" ParentNodeId="ns=1;s=Winder.Commands.SetSpool" ValueRank="0" DataType="Argument">
    <DisplayName>OutputArguments</DisplayName>
    <Description>OutputArguments</Description>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.Commands.SetSpool</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
  </UAVariable>
  <UAMethod NodeId="ns=1;s=Winder.Commands.SetTensionSetpoint" BrowseName="1:SetTensionSetpoint" ParentNodeId="ns=1;s=Winder.Commands">
    <DisplayName>SetTensionSetpoint</DisplayName>
    <Description>Fiber tension set point of ``unit`` in ACTIVE [N, a pull].</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.Commands</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=37</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=38</Reference>
    </References>
  </UAMethod>
  <UAVariable NodeId="ns=1;i=37" BrowseName="0:InputArguments" ParentNodeId="ns=1;s=Winder.Commands.SetTensionSetpoint" ValueRank="0" DataType="Argument">
    <DisplayName>InputArguments</DisplayName>
    <Description>InputArguments</Description>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.Commands.SetTensionSetpoint</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=38" BrowseName="0:OutputArguments" ParentNodeId="ns=1;s=Winder.Commands.SetTensionSetpoint" ValueRank="0" DataType="Argument">
    <DisplayName>OutputArguments</DisplayName>
    <Description>OutputArguments</Description>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.Commands.SetTensionSetpoint</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
  </UAVariable>
  <UAMethod NodeId="ns=1;s=Winder.Commands.SetTensionState" BrowseName="1:SetTensionState" ParentNodeId="ns=1;s=Winder.Commands">
    <DisplayName>SetTensionState</DisplayName>
    <Description>Tension-control state of ``unit``: ``OFF``, ``PASSIVE``, ``ACTIVE``, ``RIDE``,
``RIDE_PREP``, ``RIDE_ACTIVE`` (:class:`fogwind.vocabulary.TensionState`; transitions
out of order are refused, :mod:`fogwind.machine.tension_states`).</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.Commands</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=39</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=40</Reference>
    </References>
  </UAMethod>
  <UAVariable NodeId="ns=1;i=39" BrowseName="0:InputArguments" ParentNodeId="ns=1;s=Winder.Commands.SetTensionState" ValueRank="0" DataType="Argument">
    <DisplayName>InputArguments</DisplayName>
    <Description>InputArguments</Description>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.Commands.SetTensionState</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=40" BrowseName="0:OutputArguments" ParentNodeId="ns=1;s=Winder.Commands.SetTensionState" ValueRank="0" DataType="Argument">
    <DisplayName>OutputArguments</DisplayName>
    <Description>OutputArguments</Description>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.Commands.SetTensionState</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
  </UAVariable>
  <UAMethod NodeId="ns=1;s=Winder.Commands.SetWindingSpeed" BrowseName="1:SetWindingSpeed" ParentNodeId="ns=1;s=Winder.Commands">
    <DisplayName>SetWindingSpeed</DisplayName>
    <Description>Main-shaft winding speed [rad/s, &gt; 0, winding sense].</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.Commands</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=41</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=42</Reference>
    </References>
  </UAMethod>
  <UAVariable NodeId="ns=1;i=41" BrowseName="0:InputArguments" ParentNodeId="ns=1;s=Winder.Commands.SetWindingSpeed" ValueRank="0" DataType="Argument">
    <DisplayName>InputArguments</DisplayName>
    <Description>InputArguments</Description>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.Commands.SetWindingSpeed</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=42" BrowseName="0:OutputArguments" ParentNodeId="ns=1;s=Winder.Commands.SetWindingSpeed" ValueRank="0" DataType="Argument">
    <DisplayName>OutputArguments</DisplayName>
    <Description>OutputArguments</Description>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.Commands.SetWindingSpeed</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
  </UAVariable>
  <UAMethod NodeId="ns=1;s=Winder.Commands.SwitchRelays" BrowseName="1:SwitchRelays" ParentNodeId="ns=1;s=Winder.Commands">
    <DisplayName>SwitchRelays</DisplayName>
    <Description>Ride relay board: False = slip ring 1 to unit A, ring 2 to B; True = crossed.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.Commands</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=43</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=44</Reference>
    </References>
  </UAMethod>
  <UAVariable NodeId="ns=1;i=43" BrowseName="0:InputArguments" ParentNodeId="ns=1;s=Winder.Commands.SwitchRelays" ValueRank="0" DataType="Argument">
    <DisplayName>InputArguments</DisplayName>
    <Description>InputArguments</Description>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.Commands.SwitchRelays</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=44" BrowseName="0:OutputArguments" ParentNodeId="ns=1;s=Winder.Commands.SwitchRelays" ValueRank="0" DataType="Argument">
    <DisplayName>OutputArguments</DisplayName>
    <Description>OutputArguments</Description>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.Commands.SwitchRelays</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
  </UAVariable>
  <UAMethod NodeId="ns=1;s=Winder.Commands.Unclamp" BrowseName="1:Unclamp" ParentNodeId="ns=1;s=Winder.Commands">
    <DisplayName>Unclamp</DisplayName>
    <Description>Open the ride clamp holding ``unit`` (the coupler must hold it).</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.Commands</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=45</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=46</Reference>
    </References>
  </UAMethod>
  <UAVariable NodeId="ns=1;i=45" BrowseName="0:InputArguments" ParentNodeId="ns=1;s=Winder.Commands.Unclamp" ValueRank="0" DataType="Argument">
    <DisplayName>InputArguments</DisplayName>
    <Description>InputArguments</Description>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.Commands.Unclamp</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=46" BrowseName="0:OutputArguments" ParentNodeId="ns=1;s=Winder.Commands.Unclamp" ValueRank="0" DataType="Argument">
    <DisplayName>OutputArguments</DisplayName>
    <Description>OutputArguments</Description>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.Commands.Unclamp</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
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
      <Reference ReferenceType="HasProperty">ns=1;i=47</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=48</Reference>
    </References>
  </UAMethod>
  <UAVariable NodeId="ns=1;i=47" BrowseName="0:InputArguments" ParentNodeId="ns=1;s=Winder.Commands.WindLayer" ValueRank="0" DataType="Argument">
    <DisplayName>InputArguments</DisplayName>
    <Description>InputArguments</Description>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.Commands.WindLayer</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=48" BrowseName="0:OutputArguments" ParentNodeId="ns=1;s=Winder.Commands.WindLayer" ValueRank="0" DataType="Argument">
    <DisplayName>OutputArguments</DisplayName>
    <Description>OutputArguments</Description>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.Commands.WindLayer</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
  </UAVariable>
  <UAMethod NodeId="ns=1;s=Winder.Commands.WindTurns" BrowseName="1:WindTurns" ParentNodeId="ns=1;s=Winder.Commands">
    <DisplayName>WindTurns</DisplayName>
    <Description>Wind ``turns`` (&gt; 0) with the paying unit at the winding speed, x traversing
``direction`` (+1 towards +x, -1 towards -x) at ``pitch`` [m per turn, &gt;= 0; None: x
stays]; the shaft starts and ends at rest.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.Commands</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=49</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=50</Reference>
    </References>
  </UAMethod>
  <UAVariable NodeId="ns=1;i=49" BrowseName="0:InputArguments" ParentNodeId="ns=1;s=Winder.Commands.WindTurns" ValueRank="0" DataType="Argument">
    <DisplayName>InputArguments</DisplayName>
    <Description>InputArguments</Description>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.Commands.WindTurns</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=50" BrowseName="0:OutputArguments" ParentNodeId="ns=1;s=Winder.Commands.WindTurns" ValueRank="0" DataType="Argument">
    <DisplayName>OutputArguments</DisplayName>
    <Description>OutputArguments</Description>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.Commands.WindTurns</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
  </UAVariable>
  <UAMethod NodeId="ns=1;s=Winder.Commands.PowerOn" BrowseName="1:PowerOn" ParentNodeId="ns=1;s=Winder.Commands">
    <DisplayName>PowerOn</DisplayName>
    <Description>the machine's DIO start-up (a fresh run, before its first command)</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.Commands</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=51</Reference>
    </References>
  </UAMethod>
  <UAVariable NodeId="ns=1;i=51" BrowseName="0:OutputArguments" ParentNodeId="ns=1;s=Winder.Commands.PowerOn" ValueRank="0" DataType="Argument">
    <DisplayName>OutputArguments</DisplayName>
    <Description>OutputArguments</Description>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.Commands.PowerOn</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
  </UAVariable>
  <UAMethod NodeId="ns=1;s=Winder.Commands.Restore" BrowseName="1:Restore" ParentNodeId="ns=1;s=Winder.Commands">
    <DisplayName>Restore</DisplayName>
    <Description>put the machine back into a checkpointed state (a resumed run)</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.Commands</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=52</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=53</Reference>
    </References>
  </UAMethod>
  <UAVariable NodeId="ns=1;i=52" BrowseName="0:InputArguments" ParentNodeId="ns=1;s=Winder.Commands.Restore" ValueRank="0" DataType="Argument">
    <DisplayName>InputArguments</DisplayName>
    <Description>InputArguments</Description>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.Commands.Restore</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=53" BrowseName="0:OutputArguments" ParentNodeId="ns=1;s=Winder.Commands.Restore" ValueRank="0" DataType="Argument">
    <DisplayName>OutputArguments</DisplayName>
    <Description>OutputArguments</Description>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.Commands.Restore</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
  </UAVariable>
  <UAMethod NodeId="ns=1;s=Winder.Commands.RequestHold" BrowseName="1:RequestHold" ParentNodeId="ns=1;s=Winder.Commands">
    <DisplayName>RequestHold</DisplayName>
    <Description>hold a running wind at the next safe point: the controller emits a `held` MachineEvent (Details: turns, turns_wound, turns_left), sets Held and waits for ResumeHold; call it on a second session: the first one is waiting for the wind</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.Commands</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=54</Reference>
    </References>
  </UAMethod>
  <UAVariable NodeId="ns=1;i=54" BrowseName="0:OutputArguments" ParentNodeId="ns=1;s=Winder.Commands.RequestHold" ValueRank="0" DataType="Argument">
    <DisplayName>OutputArguments</DisplayName>
    <Description>OutputArguments</Description>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.Commands.RequestHold</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
  </UAVariable>
  <UAMethod NodeId="ns=1;s=Winder.Commands.ResumeHold" BrowseName="1:ResumeHold" ParentNodeId="ns=1;s=Winder.Commands">
    <DisplayName>ResumeHold</DisplayName>
    <Description>answer a held wind (refused when nothing is held); a host that is lost answers false (the watchdog)</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.Commands</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=55</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=56</Reference>
    </References>
  </UAMethod>
  <UAVariable NodeId="ns=1;i=55" BrowseName="0:InputArguments" ParentNodeId="ns=1;s=Winder.Commands.ResumeHold" ValueRank="0" DataType="Argument">
    <DisplayName>InputArguments</DisplayName>
    <Description>InputArguments</Description>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.Commands.ResumeHold</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=56" BrowseName="0:OutputArguments" ParentNodeId="ns=1;s=Winder.Commands.ResumeHold" ValueRank="0" DataType="Argument">
    <DisplayName>OutputArguments</DisplayName>
    <Description>OutputArguments</Description>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.Commands.ResumeHold</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
  </UAVariable>
  <UAMethod NodeId="ns=1;s=Winder.Commands.EmergencyStop" BrowseName="1:EmergencyStop" ParentNodeId="ns=1;s=Winder.Commands">
    <DisplayName>EmergencyStop</DisplayName>
    <Description>stop now, on any session and while a command runs: shaft stopped at its maximum deceleration, both units OFF with their brakes on, the axes disabled; a running command ends with Status 2</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.Commands</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=57</Reference>
    </References>
  </UAMethod>
  <UAVariable NodeId="ns=1;i=57" BrowseName="0:OutputArguments" ParentNodeId="ns=1;s=Winder.Commands.EmergencyStop" ValueRank="0" DataType="Argument">
    <DisplayName>OutputArguments</DisplayName>
    <Description>OutputArguments</Description>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.Commands.EmergencyStop</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
  </UAVariable>
  <UAMethod NodeId="ns=1;s=Winder.Commands.ClearFaults" BrowseName="1:ClearFaults" ParentNodeId="ns=1;s=Winder.Commands">
    <DisplayName>ClearFaults</DisplayName>
    <Description>clear the faults (and the emergency stop) once the machine is at rest; the axes must be homed again</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=Winder.Commands</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=58</Reference>
    </References>
  </UAMethod>
  <UAVariable NodeId="ns=1;i=58" BrowseName="0:OutputArguments" ParentNodeId="ns=1;s=Winder.Commands.ClearFaults" ValueRank="0" DataType="Argument">
    <DisplayName>OutputArguments</DisplayName>
    <Description>OutputArguments</Description>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=Winder.Commands.ClearFaults</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
  </UAVariable>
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
  <UAVariable NodeId="ns=1;s=MachineEventType.Sequence" BrowseName="1:Sequence" ParentNodeId="ns=1;s=MachineEventType" DataType="UInt32">
    <DisplayName>Sequence</DisplayName>
    <Description>1, 2, ... in the order the machine emitted them (a gap is a lost event)</Description>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=MachineEventType</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=MachineEventType.MachineTime" BrowseName="1:MachineTime" ParentNodeId="ns=1;s=MachineEventType" DataType="Double">
    <DisplayName>MachineTime</DisplayName>
    <Description>machine time of the event [s] (unit: s)</Description>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=MachineEventType</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=MachineEventType.Kind" BrowseName="1:Kind" ParentNodeId="ns=1;s=MachineEventType" DataType="String">
    <DisplayName>Kind</DisplayName>
    <Description>the event's kind (tension_state, clamp, refused, fault, checkpoint, ...)</Description>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=MachineEventType</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=MachineEventType.Details" BrowseName="1:Details" ParentNodeId="ns=1;s=MachineEventType" DataType="String">
    <DisplayName>Details</DisplayName>
    <Description>the event's other fields as a JSON object (SI where they carry a unit in their name, as the twin's)</Description>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=MachineEventType</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=MachineEventType.SignalSequence" BrowseName="1:SignalSequence" ParentNodeId="ns=1;s=MachineEventType" DataType="UInt32">
    <DisplayName>SignalSequence</DisplayName>
    <Description>Sequence of the last SignalBlock emitted before this event</Description>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=MachineEventType</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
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
  <UAVariable NodeId="ns=1;s=SignalBlockEventType.Sequence" BrowseName="1:Sequence" ParentNodeId="ns=1;s=SignalBlockEventType" DataType="UInt32">
    <DisplayName>Sequence</DisplayName>
    <Description>1, 2, ... per block (a gap is a lost block)</Description>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=SignalBlockEventType</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=SignalBlockEventType.EventSequence" BrowseName="1:EventSequence" ParentNodeId="ns=1;s=SignalBlockEventType" DataType="UInt32">
    <DisplayName>EventSequence</DisplayName>
    <Description>Sequence of the last MachineEvent emitted before this block</Description>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=SignalBlockEventType</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=SignalBlockEventType.SampleTime" BrowseName="1:SampleTime" ParentNodeId="ns=1;s=SignalBlockEventType" ValueRank="1" DataType="Double">
    <DisplayName>SampleTime</DisplayName>
    <Description>machine time of each 500 Hz sample [s] (unit: s)</Description>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=SignalBlockEventType</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=SignalBlockEventType.ShaftAngle" BrowseName="1:ShaftAngle" ParentNodeId="ns=1;s=SignalBlockEventType" ValueRank="1" DataType="Double">
    <DisplayName>ShaftAngle</DisplayName>
    <Description>main-shaft angle, unwrapped [rad] (unit: rad)</Description>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=SignalBlockEventType</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=SignalBlockEventType.ShaftSpeed" BrowseName="1:ShaftSpeed" ParentNodeId="ns=1;s=SignalBlockEventType" ValueRank="1" DataType="Double">
    <DisplayName>ShaftSpeed</DisplayName>
    <Description>main-shaft speed [rad/s] (unit: rad/s)</Description>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=SignalBlockEventType</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=SignalBlockEventType.LoadCellA" BrowseName="1:LoadCellA" ParentNodeId="ns=1;s=SignalBlockEventType" ValueRank="1" DataType="Double">
    <DisplayName>LoadCellA</DisplayName>
    <Description>unit A load-cell reading [N] (unit: N)</Description>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=SignalBlockEventType</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=SignalBlockEventType.LoadCellB" BrowseName="1:LoadCellB" ParentNodeId="ns=1;s=SignalBlockEventType" ValueRank="1" DataType="Double">
    <DisplayName>LoadCellB</DisplayName>
    <Description>unit B load-cell reading [N] (unit: N)</Description>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=SignalBlockEventType</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=SignalBlockEventType.TensionA" BrowseName="1:TensionA" ParentNodeId="ns=1;s=SignalBlockEventType" ValueRank="1" DataType="Double">
    <DisplayName>TensionA</DisplayName>
    <Description>unit A true fiber tension [N] (the twin's; NaN on hardware) (unit: N)</Description>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=SignalBlockEventType</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=SignalBlockEventType.TensionB" BrowseName="1:TensionB" ParentNodeId="ns=1;s=SignalBlockEventType" ValueRank="1" DataType="Double">
    <DisplayName>TensionB</DisplayName>
    <Description>unit B true fiber tension [N] (the twin's; NaN on hardware) (unit: N)</Description>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=SignalBlockEventType</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=SignalBlockEventType.DancerA" BrowseName="1:DancerA" ParentNodeId="ns=1;s=SignalBlockEventType" ValueRank="1" DataType="Double">
    <DisplayName>DancerA</DisplayName>
    <Description>unit A dancer position [m] (unit: m)</Description>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=SignalBlockEventType</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=SignalBlockEventType.DancerB" BrowseName="1:DancerB" ParentNodeId="ns=1;s=SignalBlockEventType" ValueRank="1" DataType="Double">
    <DisplayName>DancerB</DisplayName>
    <Description>unit B dancer position [m] (unit: m)</Description>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=SignalBlockEventType</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=SignalBlockEventType.SpoolSpeedA" BrowseName="1:SpoolSpeedA" ParentNodeId="ns=1;s=SignalBlockEventType" ValueRank="1" DataType="Double">
    <DisplayName>SpoolSpeedA</DisplayName>
    <Description>unit A supply-spool speed [rad/s] (NaN: not measured) (unit: rad/s)</Description>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=SignalBlockEventType</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=SignalBlockEventType.SpoolSpeedB" BrowseName="1:SpoolSpeedB" ParentNodeId="ns=1;s=SignalBlockEventType" ValueRank="1" DataType="Double">
    <DisplayName>SpoolSpeedB</DisplayName>
    <Description>unit B supply-spool speed [rad/s] (NaN: not measured) (unit: rad/s)</Description>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=SignalBlockEventType</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
</UANodeSet>
