//! The tests of `fmi2-schema`, the FMI 2.0 vocabulary, a module per source file: they run in
//! `fmi2`'s unit-test binary (`cargo test -p fmi2 fmi2_schema`), so the schema crate has no test
//! binary of its own.

mod description {
    use fmi2_schema::description::*;
    use fmi2_schema::*;

    /// Everything an FMI 2.0 importer may meet, from another tool: ModelExchange beside
    /// CoSimulation, SourceFiles, type definitions with an enumeration, display units, vendor
    /// annotations, variable annotations, Boolean written as `1`, dependenciesKind.
    const THIRD_PARTY: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="m" guid="{g}" generationTool="t" numberOfEventIndicators="1">
  <ModelExchange modelIdentifier="m_me" completedIntegratorStepNotNeeded="true"><SourceFiles><File name="a.c"/></SourceFiles></ModelExchange>
  <CoSimulation modelIdentifier="m" canHandleVariableCommunicationStepSize="true" canNotUseMemoryManagementFunctions="true"/>
  <UnitDefinitions><Unit name="m"><BaseUnit m="1"/></Unit><Unit name="m/s"><BaseUnit m="1" s="-1"/><DisplayUnit name="km/h" factor="0.2777777777777778"/></Unit></UnitDefinitions>
  <TypeDefinitions>
    <SimpleType name="Speed"><Real unit="m/s" min="0"/></SimpleType>
    <SimpleType name="Mode" description="modes"><Enumeration><Item name="off" value="0"/><Item name="on" value="1" description="running"/></Enumeration></SimpleType>
    <SimpleType name="Flag"><Boolean/></SimpleType>
  </TypeDefinitions>
  <LogCategories><Category name="logAll"/></LogCategories>
  <DefaultExperiment startTime="0" stopTime="10" stepSize="0.01"/>
  <VendorAnnotations><Tool name="x"><Anything deep="1"/></Tool></VendorAnnotations>
  <ModelVariables>
    <ScalarVariable name="u" valueReference="0" causality="input"><Real declaredType="Speed" start="1"/><Annotations><Tool name="y"/></Annotations></ScalarVariable>
    <ScalarVariable name="x" valueReference="1" causality="output" initial="exact"><Real unit="m" start="0"/></ScalarVariable>
    <ScalarVariable name="der(x)" valueReference="2"><Real derivative="2"/></ScalarVariable>
    <ScalarVariable name="mode" valueReference="0" causality="parameter" variability="fixed"><Enumeration declaredType="Mode" start="1"/></ScalarVariable>
    <ScalarVariable name="on" valueReference="0" causality="parameter" variability="tunable"><Boolean start="1"/></ScalarVariable>
    <ScalarVariable name="label" valueReference="0" causality="parameter" variability="fixed"><String start="a &amp; b"/></ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs><Unknown index="2" dependencies="" dependenciesKind=""/></Outputs>
    <Derivatives><Unknown index="3" dependencies="1 2" dependenciesKind="dependent fixed"/></Derivatives>
  </ModelStructure>
</fmiModelDescription>"#;

    #[test]
    fn a_third_party_description_is_read_whole() {
        let md = ModelDescription::read(THIRD_PARTY).unwrap();
        assert_eq!(md.number_of_event_indicators, Some(1));
        let me = md.model_exchange.as_ref().unwrap();
        assert!(me.completed_integrator_step_not_needed);
        let cs = md.co_simulation.as_ref().unwrap();
        assert!(cs.can_handle_variable_communication_step_size);
        let units = &md.unit_definitions.as_ref().unwrap().units;
        assert_eq!(units[1].base_unit.as_ref().unwrap().describe(), "m·s^-1");
        assert_eq!(units[1].display_units[0].name, "km/h");
        let types = &md.type_definitions.as_ref().unwrap().simple_types;
        assert!(matches!(&types[1].kind, TypeKind::Enumeration(e) if e.items[1].name == "on"));
        assert!(matches!(types[2].kind, TypeKind::Boolean(_)));
        let vars = &md.model_variables.variables;
        assert_eq!(vars.len(), 6);
        assert_eq!(vars[0].kind.declared_type(), Some("Speed"));
        assert_eq!(vars[2].causality(), Causality::Local);
        assert_eq!(vars[2].variability(), Variability::Continuous);
        assert!(matches!(&vars[2].kind, VariableKind::Real(r) if r.derivative == Some(2)));
        assert_eq!(vars[3].kind.variable_type(), VariableType::Enumeration);
        assert!(matches!(&vars[4].kind, VariableKind::Boolean(b) if b.start == Some(true)));
        assert!(
            matches!(&vars[5].kind, VariableKind::String(s) if s.start.as_deref() == Some("a & b"))
        );
        let [(_, outputs), (_, derivatives), (_, initial)] = md.model_structure.lists();
        assert_eq!(outputs[0].dependencies, Some(vec![]));
        assert_eq!(derivatives[0].dependencies, Some(vec![1, 2]));
        assert!(initial.is_empty());
        assert_eq!(md.default_experiment.unwrap().step_size, Some(0.01));
    }

    #[test]
    fn what_is_written_reads_back_equal() {
        let md = ModelDescription::read(THIRD_PARTY).unwrap();
        let text = md.write().unwrap();
        assert!(text.starts_with(
            "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<fmiModelDescription fmiVersion=\"2.0\""
        ));
        assert!(
            text.contains(r#"<Real declaredType="Speed" start="1.0"/>"#),
            "{text}"
        );
        assert!(text.contains(r#"<Unknown index="2" dependencies="" dependenciesKind=""/>"#));
        assert!(!text.contains("VendorAnnotations"));
        assert_eq!(ModelDescription::read(&text).unwrap(), md);
    }

    #[test]
    fn bad_input_is_named_by_its_place() {
        let bad = THIRD_PARTY.replace(r#"<Real unit="m" start="0"/>"#, r#"<Real start="zero"/>"#);
        let e = ModelDescription::read(&bad).unwrap_err();
        assert_eq!(
            e.path, "ModelVariables/ScalarVariable[2]/Real/@start",
            "{e}"
        );
        let bad = THIRD_PARTY.replace(r#"causality="output""#, r#"causality="out""#);
        let e = ModelDescription::read(&bad).unwrap_err();
        assert_eq!(
            e.to_string(),
            "ModelVariables/ScalarVariable[2]/@causality: unknown causality 'out'"
        );
        let bad = THIRD_PARTY.replace(r#"<Boolean start="1"/>"#, "");
        let e = ModelDescription::read(&bad).unwrap_err();
        assert!(
            e.path.starts_with("ModelVariables/ScalarVariable[5]"),
            "{e}"
        );
    }
}

mod domain {
    use fmi2_schema::*;

    #[test]
    fn admits_exactly_what_has_no_violation() {
        let domains = [
            Domain::FINITE,
            Domain::at_least(-1.0),
            Domain::positive(),
            Domain::inside(-1.0, 1.0),
            Domain::nonzero(),
            Domain::zero_or_at_least(1e-6),
            Domain {
                min: Some(-2.0),
                max: Some(3.0),
                rule: Rule::Any,
            },
            Domain {
                min: Some(1.0),
                max: Some(3.0),
                rule: Rule::OneOf(&[1, 3]),
            },
            Domain {
                min: None,
                max: Some(1.0),
                rule: Rule::AboveMin,
            },
            Domain {
                min: Some(f64::NEG_INFINITY),
                max: Some(f64::INFINITY),
                rule: Rule::Inside,
            },
        ];
        assert!(Domain::nonzero().window().is_none());
        assert!(Domain::zero_or_at_least(1e-6).window().is_none());
        let xs = [
            f64::NAN,
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::MIN,
            f64::MAX,
            -3.0,
            -2.0f64.next_down(),
            -1.0f64.next_up(),
            1.0f64.next_down(),
            1.0f64.next_up(),
            -2.0,
            -1.0,
            -1e-300,
            -0.0,
            0.0,
            1e-300,
            1e-6f64.next_down(),
            1e-6,
            0.5,
            1.0,
            2.0,
            3.0,
            1e300,
        ];
        for d in &domains {
            for &x in &xs {
                assert_eq!(d.admits(x), d.violation(x).is_none(), "{d:?} at {x}");
                if let Some([lo, hi]) = d.window() {
                    assert_eq!(lo <= x && x <= hi, d.admits(x), "window of {d:?} at {x}");
                }
            }
        }
    }
}

mod interface {
    use fmi2_schema::xml;
    use fmi2_schema::*;

    #[test]
    fn flags_are_read_written_and_listed_under_their_xml_names() {
        let text = r#"<CoSimulation modelIdentifier="m" canRunAsynchronuously="1" maxOutputDerivativeOrder="2"><SourceFiles><File name="m.c"/></SourceFiles></CoSimulation>"#;
        let cs: CoSimulation = xml::read(text).unwrap();
        assert_eq!(cs.model_identifier, "m");
        assert!(cs.can_run_asynchronuously);
        assert!(
            !cs.can_not_use_memory_management_functions,
            "absent is false"
        );
        assert_eq!(cs.max_output_derivative_order, 2);
        let flags = cs.flags();
        assert_eq!(flags.len(), 10);
        assert_eq!(flags[3], ("maxOutputDerivativeOrder", "2".to_string()));
        let written = xml::write("CoSimulation", &cs).unwrap();
        assert!(
            written.contains(r#" canRunAsynchronuously="true" "#),
            "{written}"
        );
        assert_eq!(xml::read::<CoSimulation>(&written).unwrap(), cs);
        let e = xml::read::<CoSimulation>(
            r#"<CoSimulation modelIdentifier="m" canGetAndSetFMUstate="yes"/>"#,
        )
        .unwrap_err();
        assert_eq!(e.path, "@canGetAndSetFMUstate", "{e}");
        let e = xml::read::<ModelExchange>(r#"<ModelExchange/>"#).unwrap_err();
        assert!(e.message.contains("@modelIdentifier"), "{e}");
    }
}

mod status {
    use fmi2_schema::*;
    use std::ffi::c_int;

    #[test]
    fn raw_statuses_round_trip_and_others_are_invalid() {
        for s in [
            Status::Ok,
            Status::Warning,
            Status::Discard,
            Status::Error,
            Status::Fatal,
            Status::Pending,
        ] {
            assert_eq!(Status::from_raw(s as c_int), Ok(s));
        }
        assert_eq!(Status::from_raw(6), Err(InvalidStatus(6)));
        assert_eq!(
            Status::from_raw(-1).unwrap_err().to_string(),
            "invalid status -1"
        );
        assert_eq!(Status::Error.to_string(), "Error");
        assert_eq!(Status::Ok.to_string(), "OK");
        assert_eq!(Status::Discard.name(), "fmi2Discard");
        assert!(Status::Fatal >= Status::Error && Status::Discard < Status::Error);
    }
}

mod variable {
    use fmi2_schema::*;

    #[test]
    fn spellings_round_trip_and_unknown_ones_are_named() {
        for c in [
            "parameter",
            "calculatedParameter",
            "input",
            "output",
            "local",
            "independent",
        ] {
            assert_eq!(c.parse::<Causality>().unwrap().as_str(), c);
        }
        for v in ["constant", "fixed", "tunable", "discrete", "continuous"] {
            assert_eq!(v.parse::<Variability>().unwrap().to_string(), v);
        }
        assert_eq!(
            "sometimes".parse::<Variability>().unwrap_err().to_string(),
            "unknown variability 'sometimes'"
        );
        assert_eq!("approx".parse::<Initial>(), Ok(Initial::Approx));
    }

    #[test]
    fn enumerations_move_as_integers() {
        assert_eq!(VariableType::Enumeration.value_type(), ValueType::Integer);
        assert_eq!(
            VariableType::Boolean.value_type().get_function(),
            "fmi2GetBoolean"
        );
        assert_eq!(Causality::Input.with_article(), "an input");
        assert_eq!(Causality::Parameter.with_article(), "a parameter");
    }
}

mod xml {
    use fmi2_schema::xml::*;
    use serde::{Deserialize, Serialize};

    #[derive(Debug, Deserialize, Serialize, PartialEq)]
    struct Item {
        #[serde(rename = "@x", default, serialize_with = "opt")]
        #[serde(skip_serializing_if = "Option::is_none")]
        x: Option<f64>,
        #[serde(rename = "@list", default, serialize_with = "list")]
        #[serde(skip_serializing_if = "Vec::is_empty")]
        list: Vec<f32>,
    }

    #[derive(Debug, Deserialize, Serialize, PartialEq)]
    enum Mixed {
        A(Item),
        B(Item),
    }

    #[derive(Debug, Deserialize, Serialize, PartialEq)]
    struct Doc {
        #[serde(rename = "@name")]
        name: String,
        #[serde(rename = "Item", default)]
        items: Vec<Item>,
        #[serde(rename = "Mixed")]
        mixed: MixedList,
    }

    #[derive(Debug, Deserialize, Serialize, PartialEq)]
    struct MixedList {
        #[serde(rename = "$value", default)]
        items: Vec<Mixed>,
    }

    #[test]
    fn numbers_are_written_as_the_schema_spells_them() {
        assert_eq!(0.0f64.xs(), "0.0");
        assert_eq!(1500.0f64.xs(), "1500.0");
        assert_eq!(1e-6f64.xs(), "1e-6");
        assert_eq!(f64::NEG_INFINITY.xs(), "-INF");
        assert_eq!(0.1f32.xs(), "0.1");
        assert_eq!((-3i8).xs(), "-3");
        let doc = Doc {
            name: "a&b<'\">".into(),
            items: vec![Item {
                x: Some(2.0),
                list: vec![1.0, 0.5],
            }],
            mixed: MixedList {
                items: vec![Mixed::B(Item {
                    x: None,
                    list: vec![],
                })],
            },
        };
        let text = write("Doc", &doc).unwrap();
        assert_eq!(
            text,
            "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n\
             <Doc name=\"a&amp;b&lt;&apos;&quot;&gt;\">\n  <Item x=\"2.0\" list=\"1.0 0.5\"/>\n  \
             <Mixed>\n    <B/>\n  </Mixed>\n</Doc>\n"
        );
        assert_eq!(read::<Doc>(&text).unwrap(), doc);
        assert_eq!(root_attribute(&text, "name").as_deref(), Some("a&b<'\">"));
        assert_eq!(root_attribute("<?xml version=\"1.0\"?><r/>", "name"), None);
    }

    #[test]
    fn errors_name_the_element_and_attribute() {
        let e = read::<Doc>(r#"<Doc name="d"><Item/><Item x="high"/><Mixed/></Doc>"#).unwrap_err();
        assert_eq!(e.path, "Item[2]/@x", "{e}");
        let e =
            read::<Doc>(r#"<Doc name="d"><Mixed><A/><B list="1 q"/></Mixed></Doc>"#).unwrap_err();
        assert_eq!(e.path, "Mixed/B[2]/@list[2]", "{e}");
        let e = read::<Doc>(r#"<Doc><Mixed/></Doc>"#).unwrap_err();
        assert_eq!(e.to_string(), "missing field `@name`");
    }

    #[test]
    fn the_declared_encoding_decides_how_bytes_are_read() {
        // Only the XML declaration's encoding counts, not an attribute of that name.
        assert_eq!(
            decode(
                b"<?xml version=\"1.0\"?><a encoding=\"latin1\">\xc3\xa9</a>",
                "f"
            )
            .unwrap(),
            "<?xml version=\"1.0\"?><a encoding=\"latin1\">\u{e9}</a>"
        );
        let latin = decode(b"<?xml version=\"1.0\" encoding=\"ISO-8859-1\"?>\xe9", "f").unwrap();
        assert_eq!(latin.chars().last(), Some('é'));
        assert_eq!(
            decode(b"\xEF\xBB\xBF<a>\xc3\xa9</a>", "f").unwrap(),
            "<a>é</a>"
        );
        let e = decode(b"<a>\xe9</a>", "modelDescription.xml").unwrap_err();
        assert!(e
            .message
            .starts_with("modelDescription.xml is not valid UTF-8"));
    }
}
