//! A teacher's own lesson file, dropped on the window or opened from
//! disk, and the link of a built-in lesson to share.

use super::LessonRun;
use crate::app::NeckloadApp;

impl NeckloadApp {
    /// A lesson file dropped on the window: checked and started, or its
    /// error (`FILE:LINE:COL: …`) in the notice. Nothing is lost either way.
    /// In the browser the file is read asynchronously and taken up on a
    /// later frame.
    pub(in crate::app) fn take_dropped_lesson(&mut self, ctx: &egui::Context) {
        if let Some((name, text)) = self.take_dropped_file(ctx) {
            self.open_read_lesson(&name, text);
        }
    }

    /// A file dropped on the window, once its text is there: (its name,
    /// its text or why it could not be read). In the browser the file is
    /// read asynchronously and comes on a later frame.
    pub(in crate::app) fn take_dropped_file(
        &mut self,
        ctx: &egui::Context,
    ) -> Option<(String, Result<String, String>)> {
        let dropped = ctx.input(|i| i.raw.dropped_files.clone());
        for f in dropped {
            let name = f.path().display().to_string();
            #[cfg(not(target_arch = "wasm32"))]
            {
                let text = f.bytes().map(|b| String::from_utf8_lossy(&b).into_owned());
                if let Ok(mut s) = self.dropped_text.lock() {
                    *s = Some((name, text.map_err(|e| e.to_string())));
                }
            }
            #[cfg(target_arch = "wasm32")]
            {
                let slot = self.dropped_text.clone();
                let repaint = ctx.clone();
                wasm_bindgen_futures::spawn_local(async move {
                    let text = f
                        .bytes_async()
                        .await
                        .map(|b| String::from_utf8_lossy(&b).into_owned());
                    if let Ok(mut s) = slot.lock() {
                        *s = Some((name, text));
                    }
                    repaint.request_repaint();
                });
            }
        }
        self.dropped_text.lock().ok().and_then(|mut s| s.take())
    }

    /// A dropped file's text, or why it could not be read, as the notice.
    fn open_read_lesson<E: std::fmt::Display>(&mut self, name: &str, text: Result<String, E>) {
        match text {
            Ok(t) => {
                self.open_lesson_text(&t, name);
            }
            Err(e) => self.notice = Some(format!("cannot read {name}: {e}")),
        }
    }

    /// Copies the link of what is shown (in the browser the page's whole
    /// address) and says so in the notice.
    pub fn copy_link(&mut self, ctx: &egui::Context) {
        let link = self.link();
        let (text, note) = match &self.page_url {
            Some(page) => (format!("{page}{link}"), ""),
            None => (link, ": add it after the web page's address"),
        };
        ctx.copy_text(text.clone());
        self.notice = Some(format!("copied {text}{note}"));
    }

    /// Reads a lesson file from disk (natively) and starts it; a file that
    /// cannot be read or used is named in the notice, and nothing changes.
    #[cfg(not(target_arch = "wasm32"))]
    pub fn open_lesson_file(&mut self, path: &std::path::Path) -> bool {
        match std::fs::read_to_string(path) {
            Ok(text) => self.open_lesson_text(&text, &path.display().to_string()),
            Err(e) => {
                self.notice = Some(format!("cannot read {}: {e}", path.display()));
                false
            }
        }
    }

    /// Checks a lesson file's text and starts it.
    ///
    /// Returns: whether it started; otherwise the notice says why, at the
    /// file's line and column.
    pub fn open_lesson_text(&mut self, text: &str, name: &str) -> bool {
        match super::parse_lesson(text, name, &self.model) {
            Ok(lesson) => {
                let _ = self.set_model(crate::app::SNIJDERS1991);
                self.notice = Some(format!(
                    "lesson {:?} from {name}: {} steps (a link reopens only the built-in lessons)",
                    lesson.title,
                    lesson.steps.len()
                ));
                let mut run = LessonRun::new(lesson, self.default_inputs);
                run.from_file = true;
                self.lesson = Some(run);
                self.go_to_step(0);
                true
            }
            Err(e) => {
                self.notice = Some(format!("this lesson file cannot be used: {e}"));
                false
            }
        }
    }
}
