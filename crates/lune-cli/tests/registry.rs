//! The method table is the one list: every method a front end names is a row of it.

use lune_methods::Spec;

/// The keys of the page's `STYLE` table (`assets/app.js`).
fn page_style_keys() -> Vec<String> {
    let js = include_str!("../assets/app.js");
    let start = js
        .find("const STYLE = {")
        .expect("app.js has a STYLE table");
    let body = &js[start + "const STYLE = {".len()..];
    let body = &body[..body.find("};").expect("STYLE ends")];
    body.lines()
        .filter_map(|l| l.trim().split_once(':'))
        .map(|(k, _)| k.trim().trim_matches('"').to_string())
        .filter(|k| !k.is_empty())
        .collect()
}

#[test]
fn the_page_styles_only_methods_of_the_table() {
    let keys = page_style_keys();
    assert!(keys.len() >= 10, "parsed {keys:?}");
    for k in keys {
        assert!(
            k == "voronoi" || lune_methods::method(&k).is_some(),
            "app.js styles `{k}`, which the method table lacks"
        );
    }
}

#[test]
fn the_cli_lists_name_methods_of_the_table() {
    for list in [
        lune_cli::compare::DEFAULT_GRAPHS,
        lune_cli::demo::CLEAN_GRAPHS,
        lune_cli::demo::NOISY_GRAPHS,
    ] {
        for name in list.split(',') {
            assert!(name.parse::<Spec>().is_ok(), "`{name}` is not in the table");
        }
    }
    // The demo scores only panels it draws.
    for (scored, drawn) in [
        (lune_cli::demo::CLEAN_SCORED, lune_cli::demo::CLEAN_GRAPHS),
        (lune_cli::demo::NOISY_SCORED, lune_cli::demo::NOISY_GRAPHS),
    ] {
        for name in scored {
            assert!(
                drawn.split(',').any(|d| d == *name),
                "the demo scores `{name}`, which it does not draw"
            );
        }
    }
    // The experiment's standard comparison resolves through the table.
    assert_eq!(lune_workbench::experiment::standard_algos().len(), 11);
}

#[test]
fn every_row_is_a_graph_kind_and_a_page_layer() {
    for m in lune_methods::methods() {
        let typed = m.syntax().replace("=B", "=1.5");
        assert!(typed.parse::<Spec>().is_ok(), "{typed}");
        assert!(
            lune_cli::serve::api::parse_layer(&typed).is_ok(),
            "serve refuses layer {typed}"
        );
    }
}
