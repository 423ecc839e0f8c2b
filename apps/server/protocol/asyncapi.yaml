asyncapi: 3.0.0
info:
  title: Skillflow robot interface (VDA 5050 v2.1.0 over MQTT)
  version: 0.1.0
  description: |
    How the Skillflow server (VDA 5050 "master control" / fleet manager) talks to robot services.
    Wire format is VDA 5050 v2.1.0 unchanged: topics, message schemas (vendored, verbatim, in
    `./vda5050/v2.1.0/`, MIT, see SOURCE.md there), QoS and retain flags. Everything Skillflow-specific
    is a manufacturer-specific **action type** — VDA 5050 §6.8 lets manufacturers define additional
    actions, and a robot declares the ones it supports, with typed parameters, in its factsheet
    (`protocolFeatures.agvActions[]`). Operations below are written from the server's side.

    ## Mapping (shared/formats/PROTOCOL-NOTES.md §1.9)

    | Skillflow | VDA 5050 |
    |---|---|
    | skill catalogue of a robot | retained `factsheet`, one `agvActions[]` entry per skill |
    | location / station | order node (`nodeId` = station id) |
    | **move A→B** | not an action: an **edge** A→B between nodes A and B, or, for a robot that plans its own path, a **one-node order** at B |
    | grab, store, place, paint, glue, inspect, magnetize, press, drill, screw, cut, engrave at L | action with that `actionType` on node L (schemas `*Action` below), usually `blockingType: HARD` |
    | one robot's share of the task DAG | one order; dependent steps stay unreleased (horizon) until an order update releases them |
    | cancel / pause | instant actions `cancelOrder`, `startPause` / `stopPause` (predefined) |
    | "can you do X with Y?" / "how long would X take?" | instant actions `canPerform` / `estimateDuration` (below); answer in the next `state` |
    | step status and result | `state.actionStates[]` by `actionId`: WAITING → INITIALIZING → RUNNING ⇄ PAUSED → FINISHED / FAILED, result text in `resultDescription` |
    | failure | `FAILED` plus `state.errors[]` with `errorReferences: [{referenceKey: actionId, referenceValue: …}]` |
    | online / offline | retained `connection` + last will `CONNECTIONBROKEN` |

    Parameter values use SI units like the rest of VDA 5050: metres, seconds, newtons, newton-metres.
    `actionId`s are UUIDs. The predefined `pick`/`drop`/`detectObject` stay available where they fit
    (load handling of a vehicle); `grab`/`place`/`inspect` are for manipulators acting on parts.

    ## Reliability
    QoS 0 on everything except `connection` (QoS 1, retained). There is no ack message in VDA 5050:
    the server resends an order (same `orderId` and `orderUpdateId`) until a `state` shows it, and a
    robot ignores an exact repeat. It resends at once when the robot announces itself again
    (`connection` ONLINE after a reconnect or a broker restart), otherwise after 2 s, then twice as
    late each time, at most 30 s apart. Every message carries a `headerId` counted per topic.

    ## Feasibility and duration queries
    `canPerform` and `estimateDuration` are instant actions with `blockingType: NONE` and no side
    effects, so they may be sent while an order runs. The robot reports them in `state.actionStates[]`
    under the query's `actionId` and finishes them with `resultDescription` set to a JSON document
    (schema `queryResult`). An infeasible action is a FINISHED query with `"feasible": false`; FAILED
    means the robot could not evaluate the question (with an error referencing the actionId).
    The queried action is named in parameter `actionType`, its would-be parameters in
    `actionParameters`; `actionType: move` with parameters `to` (and optionally `from`) asks about travel.

    ## Access control
    Robots authenticate with username = their `serialNumber`. Each robot may publish only its own
    state/connection/factsheet/visualization and read only its own order/instantActions; user
    `skillflow` reads and writes everything (`apps/server/config/mosquitto/acl`).
  license:
    name: VDA 5050 schemas MIT (Verband der Automobilindustrie); this document project-internal
defaultContentType: application/json

servers:
  embedded:
    host: 127.0.0.1:1883
    protocol: mqtt
    protocolVersion: 3.1.1
    description: Embedded Aedes broker for dev and tests (src/mqtt/broker.ts). MQTT 3.1.1 only, TCP_NODELAY on.
  mosquitto:
    host: '{host}:8883'
    protocol: secure-mqtt
    protocolVersion: 3.1.1
    description: Mosquitto 2.x with TLS, password file and ACL (config/mosquitto/). set_tcp_nodelay true.
    variables:
      host:
        default: localhost
    security:
      - $ref: '#/components/securitySchemes/robotLogin'
    bindings:
      mqtt:
        cleanSession: true
        keepAlive: 30
        lastWill:
          topic: uagv/v2/{manufacturer}/{serialNumber}/connection
          qos: 1
          retain: true
          message: '{"connectionState":"CONNECTIONBROKEN", …header}'
        bindingVersion: 0.2.0

channels:
  order:
    address: uagv/v2/{manufacturer}/{serialNumber}/order
    description: Fleet → robot. The robot subscribes to its own order topic only.
    parameters:
      manufacturer:
        $ref: '#/components/parameters/manufacturer'
      serialNumber:
        $ref: '#/components/parameters/serialNumber'
    messages:
      order:
        $ref: '#/components/messages/order'
  instantActions:
    address: uagv/v2/{manufacturer}/{serialNumber}/instantActions
    description: Fleet → robot. Predefined instant actions plus canPerform / estimateDuration.
    parameters:
      manufacturer:
        $ref: '#/components/parameters/manufacturer'
      serialNumber:
        $ref: '#/components/parameters/serialNumber'
    messages:
      instantActions:
        $ref: '#/components/messages/instantActions'
  state:
    address: uagv/v2/{manufacturer}/{serialNumber}/state
    description: Robot → fleet, on every event and at least every 30 s.
    parameters:
      manufacturer:
        $ref: '#/components/parameters/manufacturer'
      serialNumber:
        $ref: '#/components/parameters/serialNumber'
    messages:
      state:
        $ref: '#/components/messages/state'
  connection:
    address: uagv/v2/{manufacturer}/{serialNumber}/connection
    description: Robot (or the broker, as last will) → fleet. Retained.
    parameters:
      manufacturer:
        $ref: '#/components/parameters/manufacturer'
      serialNumber:
        $ref: '#/components/parameters/serialNumber'
    messages:
      connection:
        $ref: '#/components/messages/connection'
  factsheet:
    address: uagv/v2/{manufacturer}/{serialNumber}/factsheet
    description: Robot → fleet. Retained, so the server learns every robot's skills when it subscribes.
    parameters:
      manufacturer:
        $ref: '#/components/parameters/manufacturer'
      serialNumber:
        $ref: '#/components/parameters/serialNumber'
    messages:
      factsheet:
        $ref: '#/components/messages/factsheet'
  visualization:
    address: uagv/v2/{manufacturer}/{serialNumber}/visualization
    description: Robot → viewers, optional, high rate.
    parameters:
      manufacturer:
        $ref: '#/components/parameters/manufacturer'
      serialNumber:
        $ref: '#/components/parameters/serialNumber'
    messages:
      visualization:
        $ref: '#/components/messages/visualization'
  taskBlocked:
    address: skillflow/v1/tasks/{run}/blocked
    description: |
      Server → supervisors (transfer of control, thesis §6.4.3). Retained while the run waits for a
      person; cleared (empty retained payload) as soon as it goes on. Not VDA 5050: Skillflow's own.
      Robots may not read it; supervisors (`skillflow mqtt-client add NAME --supervisor`) may.
    parameters:
      run:
        $ref: '#/components/parameters/run'
    messages:
      taskBlocked:
        $ref: '#/components/messages/taskBlocked'
  taskResolve:
    address: skillflow/v1/tasks/{run}/resolve
    description: |
      Supervisor → server: the decision for a blocked run. Taken only if it is one of the options the
      run's `blocked` message offers; anything else is logged and ignored.
    parameters:
      run:
        $ref: '#/components/parameters/run'
    messages:
      taskResolve:
        $ref: '#/components/messages/taskResolve'

operations:
  sendOrder:
    action: send
    channel:
      $ref: '#/channels/order'
    bindings:
      mqtt: { qos: 0, retain: false, bindingVersion: 0.2.0 }
  sendInstantActions:
    action: send
    channel:
      $ref: '#/channels/instantActions'
    bindings:
      mqtt: { qos: 0, retain: false, bindingVersion: 0.2.0 }
  receiveState:
    action: receive
    channel:
      $ref: '#/channels/state'
    bindings:
      mqtt: { qos: 0, retain: false, bindingVersion: 0.2.0 }
  receiveConnection:
    action: receive
    channel:
      $ref: '#/channels/connection'
    bindings:
      mqtt: { qos: 1, retain: true, bindingVersion: 0.2.0 }
  receiveFactsheet:
    action: receive
    channel:
      $ref: '#/channels/factsheet'
    bindings:
      mqtt: { qos: 0, retain: true, bindingVersion: 0.2.0 }
  receiveVisualization:
    action: receive
    channel:
      $ref: '#/channels/visualization'
    bindings:
      mqtt: { qos: 0, retain: false, bindingVersion: 0.2.0 }
  sendTaskBlocked:
    action: send
    channel:
      $ref: '#/channels/taskBlocked'
    bindings:
      mqtt: { qos: 1, retain: true, bindingVersion: 0.2.0 }
  receiveTaskResolve:
    action: receive
    channel:
      $ref: '#/channels/taskResolve'
    bindings:
      mqtt: { qos: 1, retain: false, bindingVersion: 0.2.0 }

components:
  securitySchemes:
    robotLogin:
      type: userPassword
      description: MQTT username/password. Robots use username = serialNumber; the server uses `skillflow`.

  parameters:
    manufacturer:
      description: 'Robot manufacturer; must not contain / + # $.'
    serialNumber:
      description: "Robot serial number: characters A-Z a-z 0-9 _ . : - only. Also the robot's MQTT username."
    run:
      description: Id of a task run (as in `/api/tasks/{id}`).

  messages:
    # Payload schemas are the vendored VDA 5050 files. They declare draft 2020-12 but use only
    # draft-07 keywords. Two known defects are patched in memory by src/mqtt/validate.ts:
    # state actionStatus gains PAUSED; factsheet blockingTypes' enum moves onto its items.
    order:
      name: order
      title: Order
      payload:
        schemaFormat: application/schema+json;version=draft-07
        schema:
          $ref: ./vda5050/v2.1.0/order.schema
      examples:
        - name: moveThenGlue
          summary: move A→B as an edge, then glue at B (B held in the horizon until released)
          payload:
            headerId: 17
            timestamp: '2025-01-02T03:04:05.678Z'
            version: 2.1.0
            manufacturer: KIT
            serialNumber: arm-01
            orderId: task-42
            orderUpdateId: 0
            nodes:
              - { nodeId: station-a, sequenceId: 0, released: true, actions: [] }
              - nodeId: station-b
                sequenceId: 2
                released: false
                actions:
                  - actionType: glue
                    actionId: 3f0c6a4e-0d4b-4a8e-9a57-1d3c2b1a0f02
                    blockingType: HARD
                    actionParameters:
                      - { key: object, value: part-7 }
                      - { key: to, value: part-8 }
            edges:
              - { edgeId: station-a->station-b, sequenceId: 1, released: false, startNodeId: station-a, endNodeId: station-b, actions: [] }
        - name: stationaryGrab
          summary: one-node order for a robot that does not drive (or plans its own path to the node)
          payload:
            headerId: 3
            timestamp: '2025-01-02T03:04:05.678Z'
            version: 2.1.0
            manufacturer: KIT
            serialNumber: arm-01
            orderId: task-43
            orderUpdateId: 0
            nodes:
              - nodeId: bench-1
                sequenceId: 0
                released: true
                actions:
                  - { actionType: grab, actionId: 7b0e2d1c-4f7a-4c1e-9a55-2b8d6e0f1a03, blockingType: HARD, actionParameters: [{ key: object, value: part-7 }] }
            edges: []
    instantActions:
      name: instantActions
      title: InstantActions
      payload:
        schemaFormat: application/schema+json;version=draft-07
        schema:
          $ref: ./vda5050/v2.1.0/instantActions.schema
      examples:
        - name: canPerformPaint
          payload:
            headerId: 5
            timestamp: '2025-01-02T03:04:05.678Z'
            version: 2.1.0
            manufacturer: KIT
            serialNumber: arm-01
            actions:
              - actionType: canPerform
                actionId: 9d1e7c55-5a3c-4bb0-8d8e-6f2a1c0b0001
                blockingType: NONE
                actionParameters:
                  - { key: actionType, value: paint }
                  - { key: actionParameters, value: [{ key: object, value: part-7 }, { key: colour, value: RAL 3020 }] }
    state:
      name: state
      title: State
      description: |
        Query answers appear here as action states, e.g.
        `{actionId: 9d1e…0001, actionType: canPerform, actionStatus: FINISHED, resultDescription: '{"feasible":false,"reason":"colour_unavailable"}'}`.
      payload:
        schemaFormat: application/schema+json;version=draft-07
        schema:
          $ref: ./vda5050/v2.1.0/state.schema
    connection:
      name: connection
      title: Connection
      payload:
        schemaFormat: application/schema+json;version=draft-07
        schema:
          $ref: ./vda5050/v2.1.0/connection.schema
    factsheet:
      name: factsheet
      title: Factsheet
      description: protocolFeatures.agvActions lists the skills below the robot supports, with its own parameter declarations.
      payload:
        schemaFormat: application/schema+json;version=draft-07
        schema:
          $ref: ./vda5050/v2.1.0/factsheet.schema
    visualization:
      name: visualization
      title: Visualization
      payload:
        schemaFormat: application/schema+json;version=draft-07
        schema:
          $ref: ./vda5050/v2.1.0/visualization.schema

    taskBlocked:
      name: taskBlocked
      title: Task blocked
      payload:
        type: object
        required: [run, step, reason, why, options, timestamp]
        properties:
          run: { type: string }
          step: { type: string, description: The step that failed (the run's step key). }
          reason: { type: string, description: The reason in English. }
          why:
            type: object
            description: |
              The reason as data, to be said in the reader's language: a run message's `key` (e.g.
              `robot_failed`, `no_robot`) and its `params`, which name robots and objects by their
              display names (apps/server/src/execution/runMessages.ts lists every key).
            required: [key, params]
            properties:
              key: { type: string }
              params: { type: object }
          options:
            type: array
            items: { enum: [retry, skip, replan, abort] }
          timestamp: { type: string, format: date-time }
      examples:
        - name: inspectionFailed
          payload:
            run: 6c1f0a52-3a1e-4f53-9c1e-0b7d9f2a4e11
            step: inspect:0
            reason: Kuka could not inspect Watch 0815 at KukaCell (error)
            why:
              key: robot_failed
              params: { robot: Kuka, skill: inspect, object: Watch 0815, location: KukaCell, outcome: error }
            options: [retry, skip, replan, abort]
            timestamp: '2026-12-15T10:11:12.131Z'
    taskResolve:
      name: taskResolve
      title: Decision for a blocked task
      payload:
        type: object
        required: [action]
        properties:
          action: { enum: [retry, skip, replan, abort] }
      examples:
        - name: abort
          payload: { action: abort }

  schemas:
    # ---- typed action parameters ----------------------------------------------------------------
    # VDA 5050 carries parameters as [{key, value}]; each key below has one value type everywhere.
    # Factsheet valueDataType in brackets.
    param_object:
      description: '[STRING] Id of the object (part) the skill acts on.'
      type: object
      required: [key, value]
      properties: { key: { const: object }, value: { type: string, minLength: 1 } }
    param_location:
      description: '[STRING] A named spot reachable from the current node (grab: where the object is; store: storage slot; place: target).'
      type: object
      required: [key, value]
      properties: { key: { const: location }, value: { type: string, minLength: 1 } }
    param_to:
      description: '[STRING] Second object the first is joined to (glue, press, screw); target nodeId for move queries.'
      type: object
      required: [key, value]
      properties: { key: { const: to }, value: { type: string, minLength: 1 } }
    param_from:
      description: '[STRING] Start nodeId of a move query; default the robot''s lastNodeId.'
      type: object
      required: [key, value]
      properties: { key: { const: from }, value: { type: string, minLength: 1 } }
    param_pose:
      description: '[OBJECT] {x, y, z, theta} in metres / radians in the location frame.'
      type: object
      required: [key, value]
      properties: { key: { const: pose }, value: { $ref: '#/components/schemas/pose' } }
    param_position:
      description: '[OBJECT] {x, y, z} in metres in the object frame: where on the object.'
      type: object
      required: [key, value]
      properties: { key: { const: position }, value: { $ref: '#/components/schemas/point' } }
    param_colour:
      description: '[STRING] Colour name or code, e.g. "RAL 3020" or "#C0392B".'
      type: object
      required: [key, value]
      properties: { key: { const: colour }, value: { type: string, minLength: 1 } }
    param_area:
      description: '[STRING] Named surface of the object; default all.'
      type: object
      required: [key, value]
      properties: { key: { const: area }, value: { type: string } }
    param_coats:
      description: '[INTEGER] Number of coats; default 1.'
      type: object
      required: [key, value]
      properties: { key: { const: coats }, value: { type: integer, minimum: 1 } }
    param_glueType:
      description: '[STRING] Adhesive to use.'
      type: object
      required: [key, value]
      properties: { key: { const: glueType }, value: { type: string } }
    param_program:
      description: '[STRING] Robot-side program / path name.'
      type: object
      required: [key, value]
      properties: { key: { const: program }, value: { type: string } }
    param_criteria:
      description: '[STRING] Named inspection program or specification.'
      type: object
      required: [key, value]
      properties: { key: { const: criteria }, value: { type: string } }
    param_enable:
      description: '[BOOL] true = energize (hold), false = release.'
      type: object
      required: [key, value]
      properties: { key: { const: enable }, value: { type: boolean } }
    param_strength:
      description: '[NUMBER] Fraction 0..1 of full magnet strength; default 1.'
      type: object
      required: [key, value]
      properties: { key: { const: strength }, value: { type: number, minimum: 0, maximum: 1 } }
    param_force:
      description: '[NUMBER] Newtons.'
      type: object
      required: [key, value]
      properties: { key: { const: force }, value: { type: number, minimum: 0 } }
    param_duration:
      description: '[NUMBER] Seconds to hold the force.'
      type: object
      required: [key, value]
      properties: { key: { const: duration }, value: { type: number, minimum: 0 } }
    param_diameter:
      description: '[NUMBER] Metres.'
      type: object
      required: [key, value]
      properties: { key: { const: diameter }, value: { type: number, exclusiveMinimum: 0 } }
    param_depth:
      description: '[NUMBER] Metres.'
      type: object
      required: [key, value]
      properties: { key: { const: depth }, value: { type: number, exclusiveMinimum: 0 } }
    param_screwType:
      description: '[STRING] Screw designation, e.g. "M4x12".'
      type: object
      required: [key, value]
      properties: { key: { const: screwType }, value: { type: string } }
    param_torque:
      description: '[NUMBER] Newton-metres.'
      type: object
      required: [key, value]
      properties: { key: { const: torque }, value: { type: number, minimum: 0 } }
    param_length:
      description: '[NUMBER] Metres: cut length or cut-off position.'
      type: object
      required: [key, value]
      properties: { key: { const: length }, value: { type: number, minimum: 0 } }
    param_text:
      description: '[STRING] Text to engrave.'
      type: object
      required: [key, value]
      properties: { key: { const: text }, value: { type: string, minLength: 1 } }
    param_font:
      description: '[STRING] Font name.'
      type: object
      required: [key, value]
      properties: { key: { const: font }, value: { type: string } }
    param_actionType:
      description: '[STRING] Query subject: a skill actionType, or "move".'
      type: object
      required: [key, value]
      properties: { key: { const: actionType }, value: { type: string, minLength: 1 } }
    param_actionParameters:
      description: '[ARRAY] The [{key, value}] the queried action would be sent with.'
      type: object
      required: [key, value]
      properties: { key: { const: actionParameters }, value: { type: array, items: { type: object, required: [key, value] } } }
    param_nodeId:
      description: '[STRING] Node where the queried action would run; default the robot''s lastNodeId.'
      type: object
      required: [key, value]
      properties: { key: { const: nodeId }, value: { type: string, minLength: 1 } }

    point:
      type: object
      required: [x, y, z]
      properties: { x: { type: number }, y: { type: number }, z: { type: number } }
    pose:
      type: object
      required: [x, y, z]
      properties: { x: { type: number }, y: { type: number }, z: { type: number }, theta: { type: number } }

    # ---- skills: node actions (factsheet actionScopes [NODE], blockingTypes [HARD, SOFT]) ------
    # Each schema narrows the VDA 5050 action object. `contains` lists the required parameters.
    grabAction:
      description: Take hold of an object.
      type: object
      properties:
        actionType: { const: grab }
        blockingType: { enum: [HARD, SOFT] }
        actionParameters:
          type: array
          items:
            oneOf:
              - $ref: '#/components/schemas/param_object'
              - $ref: '#/components/schemas/param_location'
          allOf:
            - contains: { $ref: '#/components/schemas/param_object' }
    storeAction:
      description: Put a held object into storage.
      type: object
      properties:
        actionType: { const: store }
        blockingType: { enum: [HARD, SOFT] }
        actionParameters:
          type: array
          items:
            oneOf:
              - $ref: '#/components/schemas/param_object'
              - $ref: '#/components/schemas/param_location'
          allOf:
            - contains: { $ref: '#/components/schemas/param_object' }
            - contains: { $ref: '#/components/schemas/param_location' }
    placeAction:
      description: Set a held object down at a location.
      type: object
      properties:
        actionType: { const: place }
        blockingType: { enum: [HARD, SOFT] }
        actionParameters:
          type: array
          items:
            oneOf:
              - $ref: '#/components/schemas/param_object'
              - $ref: '#/components/schemas/param_location'
              - $ref: '#/components/schemas/param_pose'
          allOf:
            - contains: { $ref: '#/components/schemas/param_object' }
            - contains: { $ref: '#/components/schemas/param_location' }
    paintAction:
      description: Paint an object.
      type: object
      properties:
        actionType: { const: paint }
        blockingType: { enum: [HARD, SOFT] }
        actionParameters:
          type: array
          items:
            oneOf:
              - $ref: '#/components/schemas/param_object'
              - $ref: '#/components/schemas/param_colour'
              - $ref: '#/components/schemas/param_area'
              - $ref: '#/components/schemas/param_coats'
          allOf:
            - contains: { $ref: '#/components/schemas/param_object' }
            - contains: { $ref: '#/components/schemas/param_colour' }
    glueAction:
      description: Glue an object, optionally onto a second one.
      type: object
      properties:
        actionType: { const: glue }
        blockingType: { enum: [HARD, SOFT] }
        actionParameters:
          type: array
          items:
            oneOf:
              - $ref: '#/components/schemas/param_object'
              - $ref: '#/components/schemas/param_to'
              - $ref: '#/components/schemas/param_glueType'
              - $ref: '#/components/schemas/param_program'
          allOf:
            - contains: { $ref: '#/components/schemas/param_object' }
    inspectAction:
      description: 'Inspect an object. resultDescription: JSON {"verdict":"pass"|"fail","detail"?:string}.'
      type: object
      properties:
        actionType: { const: inspect }
        blockingType: { enum: [HARD, SOFT] }
        actionParameters:
          type: array
          items:
            oneOf:
              - $ref: '#/components/schemas/param_object'
              - $ref: '#/components/schemas/param_criteria'
          allOf:
            - contains: { $ref: '#/components/schemas/param_object' }
    magnetizeAction:
      description: Switch a magnetic gripper on or off.
      type: object
      properties:
        actionType: { const: magnetize }
        blockingType: { enum: [HARD, SOFT] }
        actionParameters:
          type: array
          items:
            oneOf:
              - $ref: '#/components/schemas/param_enable'
              - $ref: '#/components/schemas/param_object'
              - $ref: '#/components/schemas/param_strength'
          allOf:
            - contains: { $ref: '#/components/schemas/param_enable' }
    pressAction:
      description: Press an object, e.g. press-fit it into a second one.
      type: object
      properties:
        actionType: { const: press }
        blockingType: { enum: [HARD, SOFT] }
        actionParameters:
          type: array
          items:
            oneOf:
              - $ref: '#/components/schemas/param_object'
              - $ref: '#/components/schemas/param_to'
              - $ref: '#/components/schemas/param_force'
              - $ref: '#/components/schemas/param_duration'
          allOf:
            - contains: { $ref: '#/components/schemas/param_object' }
    drillAction:
      description: Drill a hole into an object.
      type: object
      properties:
        actionType: { const: drill }
        blockingType: { enum: [HARD, SOFT] }
        actionParameters:
          type: array
          items:
            oneOf:
              - $ref: '#/components/schemas/param_object'
              - $ref: '#/components/schemas/param_diameter'
              - $ref: '#/components/schemas/param_depth'
              - $ref: '#/components/schemas/param_position'
          allOf:
            - contains: { $ref: '#/components/schemas/param_object' }
            - contains: { $ref: '#/components/schemas/param_diameter' }
            - contains: { $ref: '#/components/schemas/param_depth' }
    screwAction:
      description: Drive a screw into an object.
      type: object
      properties:
        actionType: { const: screw }
        blockingType: { enum: [HARD, SOFT] }
        actionParameters:
          type: array
          items:
            oneOf:
              - $ref: '#/components/schemas/param_object'
              - $ref: '#/components/schemas/param_to'
              - $ref: '#/components/schemas/param_screwType'
              - $ref: '#/components/schemas/param_torque'
              - $ref: '#/components/schemas/param_position'
          allOf:
            - contains: { $ref: '#/components/schemas/param_object' }
    cutAction:
      description: Cut an object.
      type: object
      properties:
        actionType: { const: cut }
        blockingType: { enum: [HARD, SOFT] }
        actionParameters:
          type: array
          items:
            oneOf:
              - $ref: '#/components/schemas/param_object'
              - $ref: '#/components/schemas/param_length'
              - $ref: '#/components/schemas/param_program'
          allOf:
            - contains: { $ref: '#/components/schemas/param_object' }
    engraveAction:
      description: Engrave text into an object.
      type: object
      properties:
        actionType: { const: engrave }
        blockingType: { enum: [HARD, SOFT] }
        actionParameters:
          type: array
          items:
            oneOf:
              - $ref: '#/components/schemas/param_object'
              - $ref: '#/components/schemas/param_text'
              - $ref: '#/components/schemas/param_font'
              - $ref: '#/components/schemas/param_position'
          allOf:
            - contains: { $ref: '#/components/schemas/param_object' }
            - contains: { $ref: '#/components/schemas/param_text' }

    # ---- queries: instant actions (actionScopes [INSTANT], blockingTypes [NONE]) ---------------
    canPerformAction:
      description: |
        Could the robot perform `actionType` with `actionParameters` (at `nodeId`)? No side effects.
        Answer: state.actionStates[actionId] FINISHED, resultDescription = queryResult (durationS optional).
      type: object
      properties:
        actionType: { const: canPerform }
        blockingType: { const: NONE }
        actionParameters:
          type: array
          items:
            oneOf:
              - $ref: '#/components/schemas/param_actionType'
              - $ref: '#/components/schemas/param_actionParameters'
              - $ref: '#/components/schemas/param_nodeId'
          allOf:
            - contains: { $ref: '#/components/schemas/param_actionType' }
    estimateDurationAction:
      description: |
        How long would `actionType` with `actionParameters` (at `nodeId`) take? No side effects.
        Answer: state.actionStates[actionId] FINISHED, resultDescription = queryResult with durationS.
      type: object
      properties:
        actionType: { const: estimateDuration }
        blockingType: { const: NONE }
        actionParameters:
          type: array
          items:
            oneOf:
              - $ref: '#/components/schemas/param_actionType'
              - $ref: '#/components/schemas/param_actionParameters'
              - $ref: '#/components/schemas/param_nodeId'
          allOf:
            - contains: { $ref: '#/components/schemas/param_actionType' }
    moveQuery:
      description: |
        Parameters of a canPerform / estimateDuration query with actionType "move" (travel, not an
        action: in orders a move is an edge or a one-node order).
      type: array
      items:
        oneOf:
          - $ref: '#/components/schemas/param_to'
          - $ref: '#/components/schemas/param_from'
      allOf:
        - contains: { $ref: '#/components/schemas/param_to' }
    queryResult:
      description: JSON text in resultDescription of a FINISHED canPerform / estimateDuration (src/mqtt/skills.ts).
      oneOf:
        - type: object
          required: [feasible]
          properties:
            feasible: { const: true }
            durationS: { type: number, minimum: 0, description: Seconds; always present for estimateDuration. }
        - type: object
          required: [feasible, reason]
          properties:
            feasible: { const: false }
            reason: { type: string, description: 'snake_case code, e.g. unknown_action, out_of_reach, colour_unavailable' }
            detail: { type: string }
            refusal:
              description: >-
                Optional: the reason as data, so that the fleet can say it in its planner's language
                (packages/core/src/plan/feasibility.ts, Refusal). A refusal the fleet cannot read is
                dropped; reason and detail still say why.
              oneOf:
                - type: object
                  required: [code, object, weightKg, payloadKg]
                  properties:
                    code: { const: too_heavy }
                    object: { type: string, description: Object id. }
                    weightKg: { type: number, minimum: 0 }
                    payloadKg: { type: number, minimum: 0 }
                - type: object
                  required: [code, object, needed]
                  properties:
                    code: { const: wrong_gripper }
                    object: { type: string }
                    needed: { type: string, description: The object's required_gripper. }
                    has: { type: string, description: "The robot's gripper; absent: it has none." }
                - type: object
                  required: [code, allowed]
                  properties:
                    code: { const: robot_not_allowed }
                    allowed: { type: array, items: { type: string }, minItems: 1, description: Concepts the task allows. }
