//! Where exports go: files in a folder natively, downloads in the browser.
//! Every export button (3D view PNG, plot panel PNG, sweep CSV, solution
//! JSON) goes through [`Exports::save`].

/// The export target.
#[derive(Debug, Clone)]
pub struct Exports {
    /// Native only: the folder files are written to (the working folder
    /// unless changed; tests use a temporary one).
    pub dir: std::path::PathBuf,
}

impl Default for Exports {
    fn default() -> Exports {
        Exports {
            dir: std::path::PathBuf::from("."),
        }
    }
}

impl Exports {
    /// Saves `bytes` as `name`: a file in [`Exports::dir`] natively, a
    /// download in the browser.
    ///
    /// Returns: a message for the user naming where it went, or why not.
    pub fn save(&self, name: &str, bytes: &[u8], mime: &str) -> Result<String, String> {
        #[cfg(not(target_arch = "wasm32"))]
        {
            let _ = mime;
            let path = self.dir.join(name);
            std::fs::write(&path, bytes)
                .map_err(|e| format!("cannot write {}: {e}", path.display()))?;
            let full = std::fs::canonicalize(&path).unwrap_or(path);
            Ok(format!("saved {}", full.display()))
        }
        #[cfg(target_arch = "wasm32")]
        {
            let _ = &self.dir;
            download(name, bytes, mime)?;
            Ok(format!("downloaded {name}"))
        }
    }
}

/// `neckload-b30-a0-g10`: the pose in a file name.
pub fn pose_stem(angles_deg: [f64; 3]) -> String {
    let r = crate::core::report::round_deg;
    format!(
        "neckload-b{}-a{}-g{}",
        r(angles_deg[0]),
        r(angles_deg[1]),
        r(angles_deg[2])
    )
}

/// Encodes an egui image (a screenshot, cropped to `rect` in points at
/// `pixels_per_point`) as PNG.
pub fn png_of_region(
    image: &egui::ColorImage,
    rect: egui::Rect,
    pixels_per_point: f32,
) -> Result<Vec<u8>, String> {
    let [w, h] = image.size;
    let x0 = ((rect.min.x * pixels_per_point).round().max(0.0) as usize).min(w);
    let y0 = ((rect.min.y * pixels_per_point).round().max(0.0) as usize).min(h);
    let x1 = ((rect.max.x * pixels_per_point).round().max(0.0) as usize).min(w);
    let y1 = ((rect.max.y * pixels_per_point).round().max(0.0) as usize).min(h);
    if x1 <= x0 || y1 <= y0 {
        return Err("the region to save is empty".into());
    }
    let mut rgba = Vec::with_capacity((x1 - x0) * (y1 - y0) * 4);
    for y in y0..y1 {
        for x in x0..x1 {
            let c = image.pixels[y * w + x];
            rgba.extend_from_slice(&[c.r(), c.g(), c.b(), 255]);
        }
    }
    crate::render::offscreen::encode_png(&crate::render::offscreen::Image {
        width: (x1 - x0) as u32,
        height: (y1 - y0) as u32,
        rgba,
    })
}

/// Offers `bytes` as a file download (the browser's way to save a file).
#[cfg(target_arch = "wasm32")]
fn download(name: &str, bytes: &[u8], mime: &str) -> Result<(), String> {
    let err = |e: wasm_bindgen::JsValue| format!("{e:?}");
    let doc = web_sys::window()
        .and_then(|w| w.document())
        .ok_or("no document")?;
    let array = js_sys::Uint8Array::from(bytes);
    let parts = js_sys::Array::of1(&array);
    let opts = web_sys::BlobPropertyBag::new();
    opts.set_type(mime);
    let blob = web_sys::Blob::new_with_u8_array_sequence_and_options(&parts, &opts).map_err(err)?;
    let url = web_sys::Url::create_object_url_with_blob(&blob).map_err(err)?;
    use wasm_bindgen::JsCast;
    let a: web_sys::HtmlAnchorElement = doc
        .create_element("a")
        .map_err(err)?
        .dyn_into()
        .map_err(|_| "not an anchor")?;
    a.set_href(&url);
    a.set_download(name);
    a.click();
    let _ = web_sys::Url::revoke_object_url(&url);
    Ok(())
}
