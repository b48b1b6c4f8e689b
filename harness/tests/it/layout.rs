//! The README's layout table tells a newcomer which crates are FMUs: its role column must agree
//! with the role each crate's Cargo `description` opens with (`FMU AuvPlant: …`, `Library (…): …`,
//! `Tool (…): …`, `Test suite (…): …`, `Python extension (…): …`), for every workspace member.

use auv_harness::package::workspace_root;

fn toml_at(path: &std::path::Path) -> toml::Table {
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    text.parse()
        .unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

#[test]
fn every_crate_has_its_role_in_cargo_and_in_the_readme_table() {
    let root = workspace_root();
    let workspace = toml_at(&root.join("Cargo.toml"));
    let members = workspace["workspace"]["members"].as_array().unwrap();
    let readme = std::fs::read_to_string(root.join("README.md")).unwrap();
    let rows: Vec<Vec<&str>> = readme
        .lines()
        .skip_while(|l| !l.starts_with("| place | role (crate) |"))
        .skip(2)
        .take_while(|l| l.starts_with('|'))
        .map(|l| l.split(" | ").collect())
        .collect();
    assert!(
        !rows.is_empty(),
        "README has no layout table with a role column"
    );
    for member in members {
        let dir = member.as_str().unwrap();
        let package = &toml_at(&root.join(dir).join("Cargo.toml"))["package"];
        let (name, description) = (
            package["name"].as_str().unwrap(),
            package["description"].as_str().unwrap(),
        );
        let role = [
            ("FMU ", "**FMU**"),
            ("Library (", "library"),
            ("Tool (", "tool"),
            ("Test suite (", "test suite"),
            ("Python extension (", "Python extension"),
        ]
        .into_iter()
        .find(|(prefix, _)| description.starts_with(prefix))
        .unwrap_or_else(|| panic!("{dir}/Cargo.toml: description {description:?} names no role"))
        .1;
        let row = rows
            .iter()
            .find(|r| r[0].contains(&format!("`{dir}`")))
            .unwrap_or_else(|| panic!("README layout table has no row for `{dir}`"));
        assert!(
            row[1].starts_with(role) && row[1].contains(&format!("`{name}`")),
            "README row of `{dir}` says {:?}; its Cargo description says {role} `{name}`",
            row[1]
        );
    }
}
