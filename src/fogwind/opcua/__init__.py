"""The hardware path: fogwind driving a winder's controller over OPC UA (issue 15).

* :mod:`fogwind.opcua.model`: the winder's information model (objects, variables, methods,
  events), as data; its methods are derived from :class:`fogwind.machine.backend.Backend`;
* :mod:`fogwind.opcua.address_space`: that model built into an asyncua server;
* :mod:`fogwind.opcua.nodeset`: the model exported as NodeSet2 XML (shipped in ``data/``);
* :mod:`fogwind.opcua.reference`: the reference page ``docs/reference/opcua.md``;
* :mod:`fogwind.opcua.endpoint`: ``opcua://HOST:PORT`` addresses;
* :mod:`fogwind.opcua.softplc`: the soft PLC (the twin behind the model, paced, with a watchdog);
* :mod:`fogwind.opcua.client`: the hardware backend, an OPC UA client implementing the Backend.
"""
