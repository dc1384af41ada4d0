//! Development aid: renders a region of an SVG (logical px) enlarged, for inspection.
//! `crop FILE.svg X Y W H OUT.png`
fn main() -> anyhow::Result<()> {
    let a: Vec<String> = std::env::args().skip(1).collect();
    let svg = std::fs::read_to_string(&a[0])?;
    let v: Vec<f64> = a[1..5].iter().map(|s| s.parse().unwrap()).collect();
    let k = 4.0;
    let start = svg.find("<svg").unwrap();
    let end = start + svg[start..].find('>').unwrap();
    let header = format!(
        "<svg width=\"{}\" height=\"{}\" viewBox=\"{} {} {} {}\" stroke-linejoin=\"round\" font-family=\"DejaVu Sans, sans-serif\" xmlns=\"http://www.w3.org/2000/svg\"",
        v[2], v[3], v[0] * k, v[1] * k, v[2] * k, v[3] * k
    );
    let out = format!("{}{}{}", &svg[..start], header, &svg[end..]);
    let png = elastocap_figures::svg_to_png(&out, (v[2] * 3.0) as u32)?;
    std::fs::write(&a[5], png)?;
    Ok(())
}
