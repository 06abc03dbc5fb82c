// A node-opcua server built from the shipped NodeSet2 alone, scripted from the model (not from
// fogwind's code): every Commands method answers "done" and emits one MachineEventType event.
//
//   node server.js NODESET MACHINE_TOML PORT      prints "listening" once it serves
//
// What it shows: a foreign stack loads the file, its argument lists make the methods callable
// with the right signatures (node-opcua checks arguments against them), and fogwind's client
// runs a wind against it.
"use strict";

const crypto = require("crypto");
const fs = require("fs");
const { OPCUAServer, nodesets, DataType, StatusCodes, Variant } = require("node-opcua");

const NAMESPACE_URI = "urn:fogwind:winder";
const [nodeset, machineToml, port] = process.argv.slice(2);

async function main() {
    const server = new OPCUAServer({
        port: parseInt(port, 10), resourcePath: "/fogwind/", hostname: "127.0.0.1",
        nodeset_filename: [nodesets.standard, nodeset],
        buildInfo: { productName: "node-opcua server of the fogwind NodeSet2", manufacturerName: "node-opcua" },
        serverInfo: { applicationUri: "urn:fogwind:node-opcua-peer" },
    });
    await server.initialize();
    const space = server.engine.addressSpace;
    const ns = space.getNamespaceIndex(NAMESPACE_URI);
    const node = (id) => {
        const found = space.findNode(`ns=${ns};s=${id}`);
        if (!found) throw new Error(`the NodeSet has no node ${id}`);
        return found;
    };
    const set = (id, dataType, value) => node(id).setValueFromSource({ dataType, value });

    const toml = fs.readFileSync(machineToml, "utf-8");
    set("Winder.MachineConfiguration.Toml", DataType.String, toml);
    set("Winder.MachineConfiguration.Version", DataType.String, crypto.createHash("sha256").update(toml).digest("hex"));
    set("Winder.Identification.Manufacturer", DataType.String, "node-opcua");
    set("Winder.Heartbeat.Timeout", DataType.Double, 2.0);
    set("Winder.MachineryBuildingBlocks.MachineryItemState.CurrentState", DataType.String, "NotExecuting");
    for (const unit of ["A", "B"]) set(`Winder.SupplyUnits.${unit}.TensionState`, DataType.String, "OFF");

    const winder = node("Winder");
    const eventType = node("MachineEventType");
    let sequence = 0;
    let machineTime = 0.0;
    const commands = node("Winder.Commands");
    const calls = [];
    for (const method of commands.getComponents()) {
        const name = method.browseName.name;
        method.bindMethod(async (inputArguments, context) => {   // two parameters: node-opcua tells promise from callback by arity
            const inputs = inputArguments.map((v) => v.value);
            calls.push(name);
            if (name === "Dwell") machineTime += inputs[0];
            machineTime += 0.001;
            sequence += 1;
            winder.raiseEvent(eventType, {
                sequence: { dataType: DataType.UInt32, value: sequence },
                machineTime: { dataType: DataType.Double, value: machineTime },
                kind: { dataType: DataType.String, value: "command" },
                details: { dataType: DataType.String, value: JSON.stringify({ method: name, inputs }) },
                signalSequence: { dataType: DataType.UInt32, value: 0 },
                severity: { dataType: DataType.UInt16, value: 100 },
                message: { dataType: DataType.LocalizedText, value: { text: name } },
            });
            set("Winder.Events.LastSequence", DataType.UInt32, sequence);
            return {
                statusCode: StatusCodes.Good,
                outputArguments: [
                    new Variant({ dataType: DataType.Int32, value: 0 }),
                    new Variant({ dataType: DataType.String, value: "" }),
                    new Variant({ dataType: DataType.Double, value: machineTime }),
                    new Variant({ dataType: DataType.UInt32, value: sequence }),
                    new Variant({ dataType: DataType.UInt32, value: 0 }),
                    new Variant({ dataType: DataType.String, value: name === "Checkpoint" ? "{}" : "" }),
                ],
            };
        });
    }
    await server.start();
    process.stdout.write("listening\n");
    const stop = async () => {
        process.stderr.write(`calls: ${JSON.stringify(calls)}\n`);
        await server.shutdown(0);
        process.exit(0);
    };
    process.on("SIGTERM", stop);
    process.on("SIGINT", stop);
}

main().catch((err) => {
    process.stderr.write(`node-opcua server: ${err.stack || err}\n`);
    process.exit(1);
});
