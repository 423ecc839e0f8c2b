// Rasa's own pykwalify schema files, copied verbatim as data (no file I/O at run time).
//
// Source: the public repository RasaHQ/rasa (https://github.com/RasaHQ/rasa), files and commits below.
// Licence: Apache License 2.0, Copyright Rasa Technologies GmbH. These texts are redistributed
// unmodified under that licence; see http://www.apache.org/licenses/LICENSE-2.0.
// A test compares each constant with the copy in shared/formats/rasa/ when that folder is present.

/** rasa/shared/nlu/training_data/schemas/nlu.yml @ ba47c9629ee618d39336d182c5d704d40cb1ac34 */
export const NLU_SCHEMA_YAML = `allowempty: True
mapping:
  version:
    type: "str"
    required: False
    allowempty: False
  nlu:
    type: "seq"
    matching: "any"
    sequence:
    - type: "map"
      mapping:
        intent: &intent_anchor
          type: "str"
          allowempty: False
        metadata: &metadata_anchor
          type: "any"
          required: False
        examples: &examples_anchor
          type: "str"
    - type: "map"
      mapping:
        intent: *intent_anchor
        metadata: *metadata_anchor
        examples:
          type: "seq"
          sequence:
          - type: "map"
            mapping:
              text:
                type: "str"
                allowempty: False
              metadata: *metadata_anchor
    - type: "map"
      mapping:
        synonym:
          type: "str"
        examples: *examples_anchor
    - type: "map"
      mapping:
        regex:
          type: "str"
        examples: *examples_anchor
    - type: "map"
      mapping:
        lookup:
          type: "str"
        examples: *examples_anchor
  responses:
    # see rasa/shared/nlu/training_data/schemas/responses.yml
    include: responses
  regex;(.*):
    type: "any"
`;

/** rasa/shared/nlu/training_data/schemas/responses.yml @ ad72c47b80c58def4bf0797e3a2c7513bed95032 */
export const RESPONSES_SCHEMA_YAML = `schema;responses:
  type: "map"
  allowempty: True
  mapping:
    regex;(.+):
      type: "seq"
      required: False
      nullable: False
      func: require_response_keys
      sequence:
      - type: "map"
        required: True
        allowempty: False
        mapping:
          id:
            type: "str"
            required: False
          text:
            type: "str"
          image:
            type: "str"
          custom:
            type: "map"
            allowempty: True
          buttons:
            type: "seq"
            sequence:
            - type: "map"
              allowempty: True
              mapping:
                title:
                  type: "str"
                payload:
                  type: "str"
          button_type:
            type: "str"
          quick_replies:
            type: "seq"
            sequence:
            - type: "map"
              allowempty: True
              mapping:
                title:
                  type: "str"
                payload:
                  type: "str"
          attachment:
            type: "map"
            allowempty: True
          elements:
            type: "seq"
            sequence:
            - type: "map"
              allowempty: True
          channel:
            type: "str"
          metadata:
            type: "any"
          condition:
            type: "seq"
            sequence:
              - type: "map"
                allowempty: False
                mapping:
                  type:
                    type: "str"
                  name:
                    type: "str"
                  value:
                    type: "any"
`;

/** rasa/shared/utils/schemas/domain.yml @ d1575cef12974b2f727a11a19b6c646c0a443d26 */
export const DOMAIN_SCHEMA_YAML = `allowempty: True
mapping:
  version:
    type: "str"
    required: False
    allowempty: False
  intents:
    type: "seq"
    sequence:
    - type: "map"
      mapping:
        use_entities:
          type: "any"
        ignore_entities:
          type: "any"
      allowempty: True
    - type: "str"
  entities:
    type: "seq"
    matching: "any"
    sequence:
      - type: "map"
        mapping:
          roles:
            type: "seq"
            sequence:
              - type: "str"
          groups:
            type: "seq"
            sequence:
            - type: "str"
        allowempty: True
      - type: "str"
  actions:
    type: seq
    matching: "any"
    seq:
      - type: str
      - type: map
        mapping:
          regex;([A-Za-z]+):
            type: map
            mapping:
              send_domain:
                type: "bool"
  responses:
    # see shared/nlu/training_data/schemas/responses.yml
    include: responses

  slots:
    type: "map"
    allowempty: True
    mapping:
      regex;([A-Za-z]+):
        type: "map"
        allowempty: True
        mapping:
          influence_conversation:
            type: "bool"
            required: False
          type:
            type: "any"
            required: True
          values:
            type: "seq"
            sequence:
              - type: "any"
            required: False
          min_value:
            type: "number"
            required: False
          max_value:
            type: "number"
            required: False
          initial_value:
            type: "any"
            required: False
          mappings:
           type: "seq"
           required: True
           allowempty: False
           sequence:
              - type: "map"
                allowempty: True
                mapping:
                  type:
                    type: "str"
                  intent:
                    type: "any"
                  not_intent:
                    type: "any"
                  entity:
                    type: "str"
                  role:
                    type: "str"
                  group:
                    type: "str"
                  value:
                    type: "any"
                  action:
                    type: "str"
                  conditions:
                    type: "seq"
                    sequence:
                      - type: "map"
                        mapping:
                          active_loop:
                            type: "str"
                            nullable: True
                          requested_slot:
                            type: "str"
  forms:
    type: "map"
    required: False
    mapping:
      regex;([A-Za-z]+):
        type: "map"
        mapping:
          required_slots:
            type: "seq"
            sequence:
              - type: str
            required: False
            allowempty: True
          ignored_intents:
            type: any
  config:
    type: "map"
    allowempty: True
    mapping:
      store_entities_as_slots:
        type: "bool"
  session_config:
    type: "map"
    allowempty: True
    mapping:
      session_expiration_time:
        type: "number"
        range:
          min: 0
      carry_over_slots_to_new_session:
        type: "bool"
`;

/** rasa/shared/utils/schemas/model_config.yml @ d8a43e44a0c744ad5faf82f334525f6e32eac3f5 */
export const MODEL_CONFIG_SCHEMA_YAML = `allowempty: True
mapping:
  version:
    type: "str"
    required: False
    allowempty: False
  language:
    type: "str"
    required: False
  pipeline:
    type: "seq"
    required: False
    sequence:
    - type: "map"
      # Only validate required items but do not validate each potential config param
      # for the the components
      allowempty: True
      mapping:
        name:
          type: str
          required: True
  policies:
    type: "seq"
    required: False
    sequence:
    - type: "map"
      # Only validate required items but do not validate each potential config param
      # for the the policies
      allowempty: True
      mapping:
        name:
          type: str
          required: True
`;
