// A node-opcua client (an OPC UA stack fogwind did not write) against a fogwind winder server.
//
//   node client.js check URL        the interop steps, one JSON object per step on stdout
//   node client.js bench URL N      N SetTensionSetpoint calls, each waiting for its event from the
//                                   Server object; JSON: round trips [ms], event arrivals (CLOCK_MONOTONIC ns)
//
// It knows the model only as a foreign client would: the namespace URI and browse names.
"use strict";

const {
    OPCUAClient, AttributeIds, makeBrowsePath, constructEventFilter, ClientSubscription, ClientMonitoredItem,
    TimestampsToReturn, DataType, StatusCodes, resolveNodeId, MessageSecurityMode, SecurityPolicy,
} = require("node-opcua");

const NAMESPACE_URI = "urn:fogwind:winder";
const [mode, url, count] = process.argv.slice(2);
const out = (obj) => process.stdout.write(JSON.stringify(obj) + "\n");
const now_ns = () => process.hrtime.bigint().toString();   // CLOCK_MONOTONIC, as Python's time.monotonic_ns

async function resolve(session, ns, path) {
    const result = await session.translateBrowsePath(makeBrowsePath("RootFolder", path));
    if (result.statusCode.value !== StatusCodes.Good.value) {
        throw new Error(`browse path ${path}: ${result.statusCode.name}`);
    }
    return result.targets[0].targetId;
}

async function read(session, nodeId, attributeId = AttributeIds.Value) {
    const dv = await session.read({ nodeId, attributeId });
    return dv.value.value;
}

async function call(session, objectId, methodId, inputArguments) {
    const result = await session.call({ objectId, methodId, inputArguments });
    return {
        status: result.statusCode.name,
        inputArgumentResults: (result.inputArgumentResults || []).map((s) => s.name),
        outputs: (result.outputArguments || []).map((v) => v.value),
    };
}

function eventFilter(ns) {
    const fields = ["EventType", "SourceName", "Severity", "Message", `${ns}:Kind`, `${ns}:Sequence`, `${ns}:Details`];
    return { fields, filter: constructEventFilter(fields) };
}

async function subscribeServerEvents(session, ns, onEvent) {
    const subscription = ClientSubscription.create(session, {
        requestedPublishingInterval: 20, requestedLifetimeCount: 10000, requestedMaxKeepAliveCount: 100,
        maxNotificationsPerPublish: 0, publishingEnabled: true, priority: 1,
    });
    const { fields, filter } = eventFilter(ns);
    const item = ClientMonitoredItem.create(subscription,
        { nodeId: resolveNodeId("Server"), attributeId: AttributeIds.EventNotifier },
        { samplingInterval: 0, discardOldest: false, queueSize: 100000, filter }, TimestampsToReturn.Neither);
    item.on("changed", (values) => {
        const event = {};
        fields.forEach((name, i) => { event[name.replace(/^\d+:/, "")] = values[i].value; });
        event.EventType = event.EventType ? event.EventType.toString() : null;
        event.Message = event.Message ? event.Message.text : null;
        onEvent(event);
    });
    await new Promise((ok, fail) => { item.once("initialized", ok); item.once("err", fail); });
    return subscription;
}

async function check(session) {
    const ns = (await session.readNamespaceArray()).indexOf(NAMESPACE_URI);
    out({ step: "namespace", ok: ns > 0, ns });

    const winder = await resolve(session, ns, `/Objects/${ns}:Winder`);
    const children = (await session.browse(winder)).references.map((r) => r.browseName.name);
    out({ step: "browse", ok: children.includes("Commands") && children.includes("Identification"),
          winder: winder.toString(), children });

    const ident = {};
    for (const name of ["Manufacturer", "Model", "SerialNumber", "SoftwareRevision", "ModelVersion"]) {
        ident[name] = await read(session, await resolve(session, ns, `/Objects/${ns}:Winder/${ns}:Identification/${ns}:${name}`));
    }
    const itemState = await read(session, await resolve(session, ns,
        `/Objects/${ns}:Winder/${ns}:MachineryBuildingBlocks/${ns}:MachineryItemState/${ns}:CurrentState`));
    const build = await read(session, resolveNodeId("Server_ServerStatus_BuildInfo"));
    out({ step: "identification", ok: true, identification: ident, item_state: itemState,
          build_info: { productName: build.productName, manufacturerName: build.manufacturerName,
                        softwareVersion: build.softwareVersion, productUri: build.productUri } });

    const speed = await resolve(session, ns, `/Objects/${ns}:Winder/${ns}:MainShaft/${ns}:Speed`);
    const eu = await read(session, await resolve(session, ns, `/Objects/${ns}:Winder/${ns}:MainShaft/${ns}:Speed/EngineeringUnits`));
    const range = await read(session, await resolve(session, ns, `/Objects/${ns}:Winder/${ns}:MainShaft/${ns}:Speed/EURange`));
    const typeDef = (await session.browse({ nodeId: speed, referenceTypeId: "HasTypeDefinition", browseDirection: 0 }))
        .references.map((r) => r.nodeId.toString());
    out({ step: "analog", ok: true, type_definition: typeDef, unit_id: eu.unitId, unit: eu.displayName.text,
          unit_namespace: eu.namespaceUri, range: [range.low, range.high] });

    const commands = await resolve(session, ns, `/Objects/${ns}:Winder/${ns}:Commands`);
    const method = (name) => resolveNodeId(`ns=${ns};s=Winder.Commands.${name}`);
    const signature = await session.getArgumentDefinition(method("SetTensionSetpoint"));
    out({ step: "signature", ok: true,
          inputs: signature.inputArguments.map((a) => ({ name: a.name, dataType: a.dataType.toString(),
                                                          description: a.description.text })),
          outputs: signature.outputArguments.map((a) => a.name) });

    const events = [];
    const subscription = await subscribeServerEvents(session, ns, (e) => events.push(e));
    const calls = {};
    calls.PowerOn = await call(session, commands, method("PowerOn"), []);
    calls.SetTensionSetpoint = await call(session, commands, method("SetTensionSetpoint"), [
        { dataType: DataType.String, value: "A" }, { dataType: DataType.Double, value: 0.0588 }]);
    calls.Dwell = await call(session, commands, method("Dwell"), [{ dataType: DataType.Double, value: 0.2 }]);
    calls.DwellString = await call(session, commands, method("Dwell"), [{ dataType: DataType.String, value: "x" }]);
    calls.SetBrakeQ = await call(session, commands, method("SetBrake"), [
        { dataType: DataType.String, value: "Q" }, { dataType: DataType.Boolean, value: true }]);
    calls.DwellNone = await call(session, commands, method("Dwell"), []);
    calls.InjectFault = await call(session, commands, method("InjectFault"), [
        { dataType: DataType.String, value: "axis_drive_fault" }, { dataType: DataType.String, value: "" },
        { dataType: DataType.String, value: "x" }]);
    calls.DwellFault = await call(session, commands, method("Dwell"), [{ dataType: DataType.Double, value: 0.2 }]);
    out({ step: "calls", ok: true, calls });

    // every call's answer names the last event sequence it caused: wait for it (hang guard 60 s)
    const last = Math.max(...Object.values(calls).filter((c) => c.outputs.length).map((c) => c.outputs[3]));
    const deadline = Date.now() + 60000;
    const machineEvent = (e) => e.EventType.endsWith(";s=MachineEventType");
    while (!events.some((e) => machineEvent(e) && e.Sequence >= last) && Date.now() < deadline) {
        await new Promise((ok) => setTimeout(ok, 20));
    }
    out({ step: "events", ok: events.length > 0, last_sequence: last, events });
    await subscription.terminate();
}

async function bench(session, n) {
    const ns = (await session.readNamespaceArray()).indexOf(NAMESPACE_URI);
    const commands = await resolve(session, ns, `/Objects/${ns}:Winder/${ns}:Commands`);
    const methodId = resolveNodeId(`ns=${ns};s=Winder.Commands.SetTensionSetpoint`);
    const arrivals = {};
    let waiting = null;
    const subscription = await subscribeServerEvents(session, ns, (e) => {
        if (e.Kind !== "parameter") return;
        arrivals[e.Sequence] = now_ns();
        if (waiting && e.Sequence >= waiting.seq) { const w = waiting; waiting = null; w.ok(); }
    });
    const roundTrips = [];
    for (let i = 0; i < n; i++) {
        const t0 = process.hrtime.bigint();
        const result = await call(session, commands, methodId, [
            { dataType: DataType.String, value: "A" }, { dataType: DataType.Double, value: 0.0588 + 1e-4 * (i % 2) }]);
        roundTrips.push(Number(process.hrtime.bigint() - t0) / 1e6);
        if (result.status !== "Good" || result.outputs[0] !== 0) throw new Error(`call ${i}: ${JSON.stringify(result)}`);
        const seq = result.outputs[3];
        if (!(seq in arrivals)) {
            await new Promise((ok, fail) => {
                waiting = { seq, ok };
                setTimeout(() => fail(new Error(`event ${seq} never came`)), 60000);
            });
        }
    }
    out({ round_trip_ms: roundTrips, arrivals_ns: arrivals });
    await subscription.terminate();
}

async function main() {
    const client = OPCUAClient.create({
        endpointMustExist: false, securityMode: MessageSecurityMode.None, securityPolicy: SecurityPolicy.None,
        connectionStrategy: { maxRetry: 2, initialDelay: 200, maxDelay: 1000 },
    });
    await client.connect(url);
    const session = await client.createSession();
    try {
        if (mode === "check") await check(session);
        else if (mode === "bench") await bench(session, parseInt(count || "100", 10));
        else throw new Error(`mode ${mode}: check or bench`);
    } finally {
        await session.close();
        await client.disconnect();
    }
}

main().then(() => process.exit(0), (err) => {
    process.stderr.write(`node-opcua client: ${err.stack || err}\n`);
    process.exit(1);
});
