<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="zh_CN" sourcelanguage="en">
<context>
    <name>ArchiveMessages</name>
    <message>
        <source>This test is not in the archive.</source>
        <translation>档案中没有这项检验。</translation>
    </message>
    <message>
        <source>This test was replaced by a newer version or voided. Amend or void its current version.</source>
        <translation>这项检验已被更新的版本取代或已作废。请更正或作废它的当前版本。</translation>
    </message>
    <message>
        <source>This test cannot be archived.</source>
        <translation>这项检验无法存档。</translation>
    </message>
    <message>
        <source>The disk that holds the archive is full. Nothing was saved and the archive is unchanged. Free some space and save again.</source>
        <translation>存放档案的磁盘已满。未保存任何内容，档案保持不变。请释放一些空间后重新保存。</translation>
    </message>
    <message>
        <source>The archive cannot be written: its folder is read-only. Nothing was saved. Choose another archive folder in Preferences, or ask for write access.</source>
        <translation>档案无法写入：其文件夹为只读。未保存任何内容。请在首选项中选择其他档案文件夹，或申请写入权限。</translation>
    </message>
    <message>
        <source>Another program kept the archive locked. Nothing was saved; try again in a moment.</source>
        <translation>另一个程序一直锁定着档案。未保存任何内容；请稍后再试。</translation>
    </message>
    <message>
        <source>The archive database is damaged. Check it with &apos;brakelab-cli archive verify&apos; and restore it from a backup.</source>
        <translation>档案数据库已损坏。请用“brakelab-cli archive verify”检查，并从备份恢复。</translation>
    </message>
    <message>
        <source>The archive folder holds a file that is not a BrakeLab archive. Choose another archive folder in Preferences.</source>
        <translation>档案文件夹中的文件不是 BrakeLab 档案。请在首选项中选择其他档案文件夹。</translation>
    </message>
    <message>
        <source>The archive was made by a newer version of BrakeLab. Update BrakeLab to use it.</source>
        <translation>该档案由更新版本的 BrakeLab 创建。请升级 BrakeLab 后使用。</translation>
    </message>
    <message>
        <source>A file changed on the disk after it was read: its SHA-256 no longer matches. It was not archived; open the log again.</source>
        <translation>文件在读取后已在磁盘上被修改：其 SHA-256 已不一致。未存档；请重新打开该记录文件。</translation>
    </message>
    <message>
        <source>The archive could not be read or written.</source>
        <translation>无法读取或写入档案。</translation>
    </message>
    <message>
        <source>The archive server does not allow this to your login. Saving needs the role of an operator, amending and voiding that of a supervisor; ask the station&apos;s administrator.</source>
        <translation>档案服务器不允许您的登录账号执行此操作。保存检验需要检验员角色，更正和作废需要主管角色；请联系本站管理员。</translation>
    </message>
    <message>
        <source>The archive server needs the password of your login.</source>
        <translation>档案服务器需要您登录账号的密码。</translation>
    </message>
    <message>
        <source>These logs with this form are already archived as test %1. Nothing was saved. A corrected test is saved as an amendment of test %1.</source>
        <translation>这些原始数据和表单已存档为检验 %1，未重复保存。如需更正，请将其保存为检验 %1 的更正。</translation>
    </message>
    <message>
        <source>Test %1 (version %2) was not uploaded: an earlier version of it was not.</source>
        <translation>检验 %1（版本 %2）未上传：它的较早版本未能上传。</translation>
    </message>
    <message>
        <source>The void mark %1 was not uploaded: %2</source>
        <translation>作废标记 %1 未上传：%2</translation>
    </message>
    <message>
        <source>Test %1 (version %2) was not uploaded: %3</source>
        <translation>检验 %1（版本 %2）未上传：%3</translation>
    </message>
    <message>
        <source>The station server&apos;s database holds no BrakeLab archive, or the server has no database of that name. Check the address in Preferences, or ask the station&apos;s administrator to create the archive there.</source>
        <translation>站服务器的数据库中没有 BrakeLab 档案，或服务器上没有该名称的数据库。请在首选项中检查地址，或请站点管理员在该处创建档案。</translation>
    </message>
</context>
<context>
    <name>ReportActions</name>
    <message>
        <source>The station key %1 cannot be used to seal the record: %2 Fix or clear it in Preferences.</source>
        <translation>无法使用本站密钥 %1 为记录加盖电子印章：%2请在“首选项”中修正或清除该密钥文件。</translation>
    </message>
</context>
<context>
    <name>brakelab::ui::ArchiveActions</name>
    <message>
        <source>Save to a&amp;rchive</source>
        <translation>保存到档案(&amp;R)</translation>
    </message>
    <message>
        <source>Keep this test in the station archive: the logs, the record and every result, unchangeable</source>
        <translation>将这项检验保存到本站档案：记录文件、检验记录和全部结果，保存后不可更改</translation>
    </message>
    <message>
        <source>Arc&amp;hive…</source>
        <translation>检验档案(&amp;H)…</translation>
    </message>
    <message>
        <source>Find, open, reprint, amend or void archived tests</source>
        <translation>查找、打开、重新打印、更正或作废已存档的检验</translation>
    </message>
    <message numerus="yes">
        <source>%n earlier test(s) of this vehicle in the archive</source>
        <translation>
            <numerusform>档案中有该车辆以前的 %n 项检验</numerusform>
        </translation>
    </message>
    <message>
        <source>Cannot save to the archive</source>
        <translation>无法保存到档案</translation>
    </message>
    <message>
        <source>The record could not be printed: %1</source>
        <translation>无法生成检验记录：%1</translation>
    </message>
    <message>
        <source>Saving to the archive…</source>
        <translation>正在保存到档案…</translation>
    </message>
    <message>
        <source>Saved to the archive as test %1</source>
        <translation>已保存到档案，编号为检验 %1</translation>
    </message>
    <message>
        <source>Save to archive</source>
        <translation>保存到档案</translation>
    </message>
    <message>
        <source>This test is not in the station archive yet. Save it there now, with its logs and the record as printed?</source>
        <translation>这项检验尚未保存到本站档案。现在连同记录文件和所打印的检验记录一起保存吗？</translation>
    </message>
    <message>
        <source>This test was archived as test %1 and has changed since. Save it as a new test, or as an amendment of test %1 (a new version that replaces it; test %1 stays in the archive)?</source>
        <translation>这项检验已存档为检验 %1，此后有改动。另存为新检验，还是作为检验 %1 的更正保存（新版本取代检验 %1，检验 %1 仍保留在档案中）？</translation>
    </message>
    <message>
        <source>Save as a new test</source>
        <translation>另存为新检验</translation>
    </message>
    <message>
        <source>Amend test %1</source>
        <translation>更正检验 %1</translation>
    </message>
    <message>
        <source>Reason for the amendment of test %1:</source>
        <translation>更正检验 %1 的原因：</translation>
    </message>
    <message>
        <source>Saved to the archive as test %1 (version %2), which replaces test %3</source>
        <translation>已存档为检验 %1（第 %2 版），取代检验 %3</translation>
    </message>
</context>
<context>
    <name>brakelab::ui::ArchiveListModel</name>
    <message>
        <source>Pass</source>
        <translation>合格</translation>
    </message>
    <message>
        <source>Fail</source>
        <translation>不合格</translation>
    </message>
    <message>
        <source>Invalid</source>
        <translation>无效</translation>
    </message>
    <message>
        <source>Not judged</source>
        <translation>未判定</translation>
    </message>
    <message>
        <source>Test %1 is void (see its details)</source>
        <translation>检验 %1 已作废（见详细信息）</translation>
    </message>
    <message>
        <source>Test %1, version %2</source>
        <translation>检验 %1，第 %2 版</translation>
    </message>
    <message>
        <source>Void</source>
        <translation>已作废</translation>
    </message>
    <message>
        <source>Amended</source>
        <translation>已更正</translation>
    </message>
    <message>
        <source>Test date</source>
        <translation>检验日期</translation>
    </message>
    <message>
        <source>Plate</source>
        <translation>号牌号码</translation>
    </message>
    <message>
        <source>VIN</source>
        <translation>车辆识别代号 (VIN)</translation>
    </message>
    <message>
        <source>Make and model</source>
        <translation>厂牌型号</translation>
    </message>
    <message>
        <source>Operator</source>
        <translation>检验员</translation>
    </message>
    <message>
        <source>Site</source>
        <translation>试验地点</translation>
    </message>
    <message>
        <source>Runs</source>
        <translation>制动次数</translation>
    </message>
    <message>
        <source>Verdict</source>
        <translation>判定</translation>
    </message>
    <message>
        <source>Version</source>
        <translation>版本</translation>
    </message>
    <message>
        <source>Status</source>
        <translation>状态</translation>
    </message>
    <message>
        <source>Synced</source>
        <translation>已同步</translation>
    </message>
    <message>
        <source>%1, synced</source>
        <translation>%1，已同步</translation>
    </message>
</context>
<context>
    <name>brakelab::ui::ArchiveWindow</name>
    <message>
        <source>Archive: %1</source>
        <translation>档案：%1</translation>
    </message>
    <message>
        <source>Searching…</source>
        <translation>正在查找…</translation>
    </message>
    <message>
        <source>No test saved yet: File &gt; Save to archive keeps the first one here</source>
        <translation>尚未保存任何检验：“文件 &gt; 保存到档案”会把第一项检验保存在这里</translation>
    </message>
    <message>
        <source>The newest 500 tests that match; narrow the search</source>
        <translation>显示符合条件的最新 500 项检验；请缩小查找范围</translation>
    </message>
    <message numerus="yes">
        <source>%n test(s)</source>
        <translation>
            <numerusform>%n 项检验</numerusform>
        </translation>
    </message>
    <message>
        <source>Test %1, version %2</source>
        <translation>检验 %1，第 %2 版</translation>
    </message>
    <message>
        <source>Void since %1, by %2: %3</source>
        <translation>%1 由 %2 作废：%3</translation>
    </message>
    <message>
        <source>Replaced by test %1: this version is kept unchanged.</source>
        <translation>已被检验 %1 取代：本版本原样保留。</translation>
    </message>
    <message>
        <source>Amends test %1 (%2, by %3)</source>
        <translation>更正检验 %1（%2，更正人 %3）</translation>
    </message>
    <message>
        <source>Plate</source>
        <translation>号牌号码</translation>
    </message>
    <message>
        <source>VIN</source>
        <translation>车辆识别代号 (VIN)</translation>
    </message>
    <message>
        <source>Make and model</source>
        <translation>厂牌型号</translation>
    </message>
    <message>
        <source>Test date</source>
        <translation>检验日期</translation>
    </message>
    <message>
        <source>Site</source>
        <translation>试验地点</translation>
    </message>
    <message>
        <source>Operator</source>
        <translation>检验员</translation>
    </message>
    <message>
        <source>Station</source>
        <translation>检验机构</translation>
    </message>
    <message>
        <source>Reviewer</source>
        <translation>审核人</translation>
    </message>
    <message>
        <source>GB 7258 preset</source>
        <translation>GB 7258 限值</translation>
    </message>
    <message>
        <source>none (no verdict)</source>
        <translation>无（不判定）</translation>
    </message>
    <message>
        <source>Verdict</source>
        <translation>判定</translation>
    </message>
    <message>
        <source>Saved</source>
        <translation>保存时间</translation>
    </message>
    <message>
        <source>%1 by %2</source>
        <translation>%1，%2</translation>
    </message>
    <message>
        <source>Runs as saved</source>
        <translation>保存时的制动结果</translation>
    </message>
    <message>
        <source>Run</source>
        <translation>次序</translation>
    </message>
    <message>
        <source>Files (SHA-256)</source>
        <translation>文件（SHA-256）</translation>
    </message>
    <message>
        <source>Printed record</source>
        <translation>打印的检验记录</translation>
    </message>
    <message>
        <source>Versions of this test</source>
        <translation>这项检验的各版本</translation>
    </message>
    <message>
        <source>Version %1: test %2, saved %3</source>
        <translation>第 %1 版：检验 %2，保存于 %3</translation>
    </message>
    <message>
        <source>Cannot open the test</source>
        <translation>无法打开这项检验</translation>
    </message>
    <message>
        <source>Export the test into a folder</source>
        <translation>将检验导出到文件夹</translation>
    </message>
    <message>
        <source>Cannot export the test</source>
        <translation>无法导出这项检验</translation>
    </message>
    <message>
        <source>Exported to %1: %2</source>
        <translation>已导出到 %1：%2</translation>
    </message>
    <message>
        <source>Reprint the archived record</source>
        <translation>重新打印存档的检验记录</translation>
    </message>
    <message>
        <source>Cannot reprint the record</source>
        <translation>无法重新打印检验记录</translation>
    </message>
    <message>
        <source>%1 could not be written: %2</source>
        <translation>无法写入 %1：%2</translation>
    </message>
    <message>
        <source>The archived record of test %1 was written to %2</source>
        <translation>检验 %1 的存档检验记录已写入 %2</translation>
    </message>
    <message>
        <source>No print service (CUPS lp) was found: the archived record is open in the PDF viewer; print it from there</source>
        <translation>未找到打印服务（CUPS lp）：存档的检验记录已在 PDF 阅读器中打开，请从那里打印</translation>
    </message>
    <message>
        <source>Record of test %1</source>
        <translation>检验 %1 的检验记录</translation>
    </message>
    <message>
        <source>The print service refused the record: %1</source>
        <translation>打印服务拒绝了该检验记录：%1</translation>
    </message>
    <message>
        <source>The archived record of test %1 was sent to the printer %2</source>
        <translation>检验 %1 的存档检验记录已发送到打印机 %2</translation>
    </message>
    <message>
        <source>(default)</source>
        <translation>（默认）</translation>
    </message>
    <message>
        <source>Void test %1</source>
        <translation>作废检验 %1</translation>
    </message>
    <message>
        <source>A void test stays in the archive, marked void with the reason, who and when. It cannot be undone.</source>
        <translation>作废的检验仍保留在档案中，并注明作废原因、作废人和时间。作废后不能撤销。</translation>
    </message>
    <message>
        <source>Reason</source>
        <translation>原因</translation>
    </message>
    <message>
        <source>Voided by</source>
        <translation>作废人</translation>
    </message>
    <message>
        <source>Void the test</source>
        <translation>作废这项检验</translation>
    </message>
    <message>
        <source>Cannot void the test</source>
        <translation>无法作废这项检验</translation>
    </message>
    <message>
        <source>Test %1 is void</source>
        <translation>检验 %1 已作废</translation>
    </message>
    <message>
        <source>Cannot amend the test</source>
        <translation>无法更正这项检验</translation>
    </message>
    <message>
        <source>Amend test %1</source>
        <translation>更正检验 %1</translation>
    </message>
    <message>
        <source>The amendment is saved as a new version of the test, linked to this one, which stays in the archive unchanged. The archived logs are evaluated again with the corrected data and a new record is printed.</source>
        <translation>更正保存为这项检验的新版本，并与本版本关联；本版本原样保留在档案中。系统用更正后的数据重新评价存档的记录文件，并生成新的检验记录。</translation>
    </message>
    <message>
        <source>Inspection body</source>
        <translation>检验机构</translation>
    </message>
    <message>
        <source>Reason for the amendment</source>
        <translation>更正原因</translation>
    </message>
    <message>
        <source>Amended by</source>
        <translation>更正人</translation>
    </message>
    <message>
        <source>Save the amendment</source>
        <translation>保存更正</translation>
    </message>
    <message>
        <source>Evaluating the archived logs with the corrected data…</source>
        <translation>正在用更正后的数据评价存档的记录文件…</translation>
    </message>
    <message>
        <source>Saved as test %1, which replaces test %2</source>
        <translation>已保存为检验 %1，取代检验 %2</translation>
    </message>
    <message>
        <source>Archive — BrakeLab</source>
        <translation>检验档案 — BrakeLab</translation>
    </message>
    <message>
        <source>&amp;Search</source>
        <translation>查找(&amp;S)</translation>
    </message>
    <message>
        <source>Plate, VIN, make and model, operator or site</source>
        <translation>号牌号码、VIN、厂牌型号、检验员或试验地点</translation>
    </message>
    <message>
        <source>From</source>
        <translation>从</translation>
    </message>
    <message>
        <source>to</source>
        <translation>至</translation>
    </message>
    <message>
        <source>&amp;Verdict</source>
        <translation>判定(&amp;V)</translation>
    </message>
    <message>
        <source>All</source>
        <translation>全部</translation>
    </message>
    <message>
        <source>&amp;Open in the session</source>
        <translation>在会话中打开(&amp;O)</translation>
    </message>
    <message>
        <source>Load the test&apos;s logs, form and settings into the main window (the results are checked against the archived ones)</source>
        <translation>将这项检验的记录文件、检验记录表和设置载入主窗口（结果会与存档结果核对）</translation>
    </message>
    <message>
        <source>&amp;Reprint record…</source>
        <translation>重新打印检验记录(&amp;R)…</translation>
    </message>
    <message>
        <source>&amp;Export…</source>
        <translation>导出(&amp;E)…</translation>
    </message>
    <message>
        <source>Write the raw logs, record.pdf and results.json into a folder</source>
        <translation>将原始记录文件、record.pdf 和 results.json 写入文件夹</translation>
    </message>
    <message>
        <source>&amp;Amend…</source>
        <translation>更正(&amp;A)…</translation>
    </message>
    <message>
        <source>Correct the test: a new version that replaces this one, which is kept</source>
        <translation>更正这项检验：生成取代本版本的新版本，本版本仍保留</translation>
    </message>
    <message>
        <source>&amp;Void…</source>
        <translation>作废(&amp;V)…</translation>
    </message>
    <message>
        <source>Mark the test void, with a reason; it stays in the archive</source>
        <translation>注明原因并将这项检验作废；它仍保留在档案中</translation>
    </message>
    <message>
        <source>Refresh</source>
        <translation>刷新</translation>
    </message>
    <message>
        <source>Uploading to the station server…</source>
        <translation>正在上传到站服务器…</translation>
    </message>
    <message>
        <source>Not synced</source>
        <translation>未同步</translation>
    </message>
    <message>
        <source>Cannot sync with the station server</source>
        <translation>无法与站服务器同步</translation>
    </message>
    <message>
        <source>Synced with %1: %2 uploaded, %3 already on the server.</source>
        <translation>已与 %1 同步：上传 %2，服务器上已有 %3 项。</translation>
    </message>
    <message>
        <source>Some tests were not uploaded</source>
        <translation>部分检验未上传</translation>
    </message>
    <message numerus="yes">
        <source>The station server did not take %n test(s). Amendments and voids are uploaded by a supervisor&apos;s login; ask the station&apos;s supervisor to sync this computer.</source>
        <translation>
            <numerusform>站服务器未接收 %n 项检验。更正和作废须由主管的登录账号上传；请本站主管为这台计算机执行同步。</numerusform>
        </translation>
    </message>
    <message>
        <source>Server login</source>
        <translation>服务器登录账号</translation>
    </message>
    <message>
        <source>&amp;Sync to station server</source>
        <translation>同步到站服务器(&amp;S)</translation>
    </message>
    <message>
        <source>Upload the tests of this computer&apos;s archive that the station server %1 does not hold yet; nothing is uploaded twice</source>
        <translation>把本机档案中站服务器 %1 尚未保存的检验上传到服务器；不会重复上传</translation>
    </message>
    <message>
        <source>Signed</source>
        <translation>签名</translation>
    </message>
    <message>
        <source>by the station key %1</source>
        <translation>本站密钥 %1</translation>
    </message>
    <message>
        <source>INVALID: changed after the station key %1 signed it</source>
        <translation>无效：本站密钥 %1 签名后内容已被修改</translation>
    </message>
    <message>
        <source>Discard the changes</source>
        <translation>放弃修改</translation>
    </message>
    <message>
        <source>What was typed into this dialog is lost. Discard it?</source>
        <translation>在此对话框中填写的内容将丢失。是否放弃？</translation>
    </message>
    <message>
        <source>Close</source>
        <translation>关闭</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1：%2</translation>
    </message>
    <message>
        <source>Reprint a void test</source>
        <translation>重新打印已作废的检验</translation>
    </message>
    <message>
        <source>Test %1 is void since %2 (voided by %3: %4).

Its record is printed anew with VOID across every page, with the reason, the date and who voided it. Reprint it?</source>
        <translation>检验 %1 已于 %2 作废（作废人 %3：%4）。

其检验记录将重新生成，每页均印有“作废”字样及作废原因、日期和作废人。是否重新打印？</translation>
    </message>
    <message>
        <source>Print the archived record exactly as it was issued; a void test&apos;s record is printed anew, marked VOID on every page</source>
        <translation>按出具时的原样打印存档的检验记录；已作废检验的记录重新生成，每页标注“作废”</translation>
    </message>
    <message>
        <source>The archived inspection data or settings of this test cannot be read.

%1</source>
        <translation>无法读取这项检验存档的检验记录表或设置。

%1</translation>
    </message>
    <message>
        <source>The station key is locked: this archive can be read, but no test can be saved, amended or voided until the key is unlocked.</source>
        <translation>站点密钥已锁定：可以查阅本档案，但在解锁密钥之前，不能保存、更正或作废任何检测。</translation>
    </message>
    <message>
        <source>&amp;Unlock the station key…</source>
        <translation>解锁站点密钥(&amp;U)…</translation>
    </message>
</context>
<context>
    <name>brakelab::ui::ArchiveWorker</name>
    <message>
        <source>Password of the archive server</source>
        <translation>档案服务器密码</translation>
    </message>
    <message>
        <source>The archive server %1 asks for the password of the login %2. BrakeLab keeps it until it is closed and never saves it.</source>
        <translation>档案服务器 %1 要求输入登录账号 %2 的密码。BrakeLab 仅在关闭前记住该密码，从不保存。</translation>
    </message>
</context>
<context>
    <name>brakelab::ui::HeavyVehicleForm</name>
    <message>
        <source>Heavy-vehicle data (ISO 15037-2 Annex A and B, optional)</source>
        <translation>重型汽车数据（ISO 15037-2 附录 A 和 B，选填）</translation>
    </message>
    <message>
        <source>Printed as extra pages of the record when filled in</source>
        <translation>填写后作为检验记录的附加页打印</translation>
    </message>
    <message>
        <source>Axles</source>
        <translation>轴数</translation>
    </message>
    <message>
        <source>Shown</source>
        <translation>显示</translation>
    </message>
    <message>
        <source> (Annex B)</source>
        <translation>（附录 B）</translation>
    </message>
    <message>
        <source> (Annex A)</source>
        <translation>（附录 A）</translation>
    </message>
    <message>
        <source>axle %1</source>
        <translation>轴 %1</translation>
    </message>
    <message>
        <source>not given</source>
        <translation>未填写</translation>
    </message>
    <message>
        <source>Yes</source>
        <translation>是</translation>
    </message>
    <message>
        <source>No</source>
        <translation>否</translation>
    </message>
    <message>
        <source>Axle %1</source>
        <translation>轴 %1</translation>
    </message>
</context>
<context>
    <name>brakelab::ui::InspectionFormWidget</name>
    <message>
        <source>Vehicle</source>
        <translation>车辆信息</translation>
    </message>
    <message>
        <source>Test conditions</source>
        <translation>测试条件</translation>
    </message>
    <message>
        <source>Limits and operator</source>
        <translation>限值与检验员</translation>
    </message>
    <message>
        <source>Plate number</source>
        <translation>号牌号码</translation>
    </message>
    <message>
        <source>VIN</source>
        <translation>车辆识别代号 (VIN)</translation>
    </message>
    <message>
        <source>Make and model</source>
        <translation>厂牌型号</translation>
    </message>
    <message>
        <source>Transmission</source>
        <translation>变速器类型</translation>
    </message>
    <message>
        <source>Vehicle length</source>
        <translation>车辆长度</translation>
    </message>
    <message>
        <source>Vehicle width</source>
        <translation>车辆宽度</translation>
    </message>
    <message>
        <source>Test site</source>
        <translation>试验地点</translation>
    </message>
    <message>
        <source>Date and time</source>
        <translation>日期时间</translation>
    </message>
    <message>
        <source>Ambient temperature</source>
        <translation>环境温度</translation>
    </message>
    <message>
        <source>Wind speed</source>
        <translation>风速</translation>
    </message>
    <message>
        <source>Relative humidity</source>
        <translation>相对湿度</translation>
    </message>
    <message>
        <source>Nominal braking speed</source>
        <translation>名义制动初速度</translation>
    </message>
    <message>
        <source>Lane width</source>
        <translation>车道规定宽度</translation>
    </message>
    <message>
        <source>GB 7258 preset</source>
        <translation>GB 7258 限值</translation>
    </message>
    <message>
        <source>Brake system</source>
        <translation>制动系统</translation>
    </message>
    <message>
        <source>Operator</source>
        <translation>检验员</translation>
    </message>
    <message>
        <source>None (no verdict)</source>
        <translation>无（不判定）</translation>
    </message>
    <message>
        <source>As the preset</source>
        <translation>按限值预设</translation>
    </message>
    <message>
        <source>%1 (t_r ≤ %2 s)</source>
        <translation>%1（t_r ≤ %2 s）</translation>
    </message>
    <message>
        <source>not given</source>
        <translation>未填写</translation>
    </message>
    <message>
        <source> mm</source>
        <translation> mm</translation>
    </message>
    <message>
        <source> °C</source>
        <translation> °C</translation>
    </message>
    <message>
        <source> m/s</source>
        <translation> m/s</translation>
    </message>
    <message>
        <source> %</source>
        <translation> %</translation>
    </message>
    <message>
        <source>as the preset</source>
        <translation>按限值预设</translation>
    </message>
    <message>
        <source> km/h</source>
        <translation> km/h</translation>
    </message>
    <message>
        <source> m</source>
        <translation> m</translation>
    </message>
    <message>
        <source>e.g. 粤A12345</source>
        <translation>例如 粤A12345</translation>
    </message>
    <message>
        <source>17 characters</source>
        <translation>17 位字符</translation>
    </message>
    <message>
        <source>0 to 40 °C</source>
        <translation>0 °C～40 °C</translation>
    </message>
    <message>
        <source>at most 3 m/s</source>
        <translation>不大于 3 m/s</translation>
    </message>
    <message>
        <source>at most 95 %</source>
        <translation>不大于 95 %</translation>
    </message>
    <message>
        <source>GB/T 44415-2024 %1: %2</source>
        <translation>GB/T 44415—2024 %1：%2</translation>
    </message>
    <message>
        <source>%1 outside GB/T 44415-2024 %2 (%3)</source>
        <translation>%1 不符合 GB/T 44415—2024 %2（%3）</translation>
    </message>
    <message>
        <source>Main antenna ahead of the centre</source>
        <translation>主天线位于车辆中心前方</translation>
    </message>
    <message>
        <source>Main antenna left of the centre</source>
        <translation>主天线位于车辆中心左侧</translation>
    </message>
    <message>
        <source>Transverse slope of the road</source>
        <translation>试验道路横向坡度</translation>
    </message>
    <message>
        <source>From the site survey: one antenna cannot measure it (GB/T 44415-2024 5.2.2: at most 2.0 %)</source>
        <translation>取自场地测量：单个天线无法测得（GB/T 44415—2024 5.2.2：不大于 2.0%）</translation>
    </message>
    <message>
        <source>GB/T 44415-2024 6.2.3 puts the main antenna at the vehicle centre; on a truck or bus it often sits on the cab. Give its position and the positions are converted to the centre.</source>
        <translation>GB/T 44415—2024 6.2.3 要求主天线放置在车辆中央；货车或客车上主天线常装在驾驶室顶部。填写其位置后，位置数据将换算到车辆中心。</translation>
    </message>
    <message>
        <source>at most 2.0 %</source>
        <translation>不大于 2.0%</translation>
    </message>
    <message>
        <source> m/s²</source>
        <translation> m/s²</translation>
    </message>
    <message>
        <source>Start of the run</source>
        <translation>制动起始触发</translation>
    </message>
    <message>
        <source>Trigger threshold</source>
        <translation>触发阈值</translation>
    </message>
    <message>
        <source>Brake pedal switch (event input)</source>
        <translation>制动踏板开关（事件输入）</translation>
    </message>
    <message>
        <source>Channel of the log above</source>
        <translation>记录通道超过</translation>
    </message>
    <message>
        <source>Deceleration above</source>
        <translation>减速度超过</translation>
    </message>
    <message>
        <source>GB/T 44415-2024 5.4.2.4 wants the brake pedal switch on the receiver&apos;s event input. A log without it can be evaluated from a channel it logged (e.g. brake pressure) or from the deceleration crossing a threshold; such runs are listed as a deviation and never conform.</source>
        <translation>GB/T 44415-2024 5.4.2.4 要求将制动踏板开关接入接收机的事件输入端。没有踏板信号的记录，可以用其记录的某个通道（如制动压力）或减速度超过阈值作为制动起始；这样的试验列为偏离，不会判为符合。</translation>
    </message>
    <message>
        <source>Vehicle and conditions</source>
        <translation>车辆与试验条件</translation>
    </message>
    <message>
        <source>Preparation</source>
        <translation>试验准备</translation>
    </message>
    <message>
        <source>The preparation of GB/T 44415-2024 clause 6 and the site of 5.2.1 and 5.2.3, answered once per test</source>
        <translation>GB/T 44415—2024 第 6 章的试验准备及 5.2.1、5.2.3 的场地要求，每次检验确认一次</translation>
    </message>
</context>
<context>
    <name>brakelab::ui::InstrumentDialog</name>
    <message>
        <source>New instrument</source>
        <translation>新仪器</translation>
    </message>
    <message>
        <source>Instrument %1</source>
        <translation>仪器 %1</translation>
    </message>
    <message>
        <source>not given</source>
        <translation>未填写</translation>
    </message>
    <message>
        <source>Identification</source>
        <translation>标识</translation>
    </message>
    <message>
        <source>Role</source>
        <translation>用途</translation>
    </message>
    <message>
        <source>Vendor</source>
        <translation>生产厂家</translation>
    </message>
    <message>
        <source>Model</source>
        <translation>型号</translation>
    </message>
    <message>
        <source>Serial number</source>
        <translation>出厂编号</translation>
    </message>
    <message>
        <source>Firmware</source>
        <translation>固件版本</translation>
    </message>
    <message>
        <source>Constellations</source>
        <translation>卫星系统</translation>
    </message>
    <message>
        <source>, </source>
        <translation>，</translation>
    </message>
    <message>
        <source>e.g. GPS, BDS</source>
        <translation>例如 GPS, BDS</translation>
    </message>
    <message>
        <source>Frequencies</source>
        <translation>频点</translation>
    </message>
    <message>
        <source>e.g. L1, L5, B1I, B3I</source>
        <translation>例如 L1, L5, B1I, B3I</translation>
    </message>
    <message>
        <source>GB/T 44415-2024 5.4.1.1: a multi-frequency receiver using BeiDou (BDS).</source>
        <translation>GB/T 44415—2024 5.4.1.1：应使用支持北斗（BDS）的多频接收机。</translation>
    </message>
    <message>
        <source>Calibration certificate</source>
        <translation>校准证书</translation>
    </message>
    <message>
        <source>Certificate number</source>
        <translation>证书编号</translation>
    </message>
    <message>
        <source>Calibration laboratory</source>
        <translation>校准机构</translation>
    </message>
    <message>
        <source>Calibrated on</source>
        <translation>校准日期</translation>
    </message>
    <message>
        <source>Valid until</source>
        <translation>有效期至</translation>
    </message>
    <message>
        <source>Maximum permissible errors (certificate)</source>
        <translation>证书给出的最大允许误差</translation>
    </message>
    <message>
        <source>Time (PPS against UTC)</source>
        <translation>时间（秒脉冲相对 UTC）</translation>
    </message>
    <message>
        <source> µs</source>
        <translation> µs</translation>
    </message>
    <message>
        <source>Speed</source>
        <translation>速度</translation>
    </message>
    <message>
        <source> km/h</source>
        <translation> km/h</translation>
    </message>
    <message>
        <source>Position</source>
        <translation>位置</translation>
    </message>
    <message>
        <source> mm</source>
        <translation> mm</translation>
    </message>
    <message>
        <source>Heading</source>
        <translation>航向</translation>
    </message>
    <message>
        <source> °</source>
        <translation> °</translation>
    </message>
    <message>
        <source>Force (force meter)</source>
        <translation>力值（踏板力计）</translation>
    </message>
    <message>
        <source> N</source>
        <translation> N</translation>
    </message>
    <message>
        <source>GB/T 44415-2024 Table 1: time ±1 µs, speed ±0.25 km/h, position ±25 mm, heading ±0.3°; 5.4.2.3: a force meter within ±5 N.</source>
        <translation>GB/T 44415—2024 表 1：时间 ±1 µs，速度 ±0.25 km/h，位置 ±25 mm，航向 ±0.3°；5.4.2.3：踏板力计误差不超过 ±5 N。</translation>
    </message>
    <message>
        <source>Pedal device (GB/T 44415-2024 5.4.2)</source>
        <translation>踏板装置：GB/T 44415—2024 5.4.2</translation>
    </message>
    <message>
        <source>Trigger force</source>
        <translation>触发力</translation>
    </message>
    <message>
        <source>Switch delay</source>
        <translation>开关延迟</translation>
    </message>
    <message>
        <source> ms</source>
        <translation> ms</translation>
    </message>
    <message>
        <source>5.4.2.2: the switch fires before the pedal force reaches 10 N; 5.4.2.3: its delay is at most 5 ms.</source>
        <translation>5.4.2.2：踏板力达到 10 N 之前开关即应触发；5.4.2.3：其延迟不超过 5 ms。</translation>
    </message>
    <message>
        <source>Other</source>
        <translation>其他</translation>
    </message>
    <message>
        <source>Notes</source>
        <translation>备注</translation>
    </message>
    <message>
        <source>Retired on</source>
        <translation>停用日期</translation>
    </message>
    <message>
        <source>in service</source>
        <translation>在用</translation>
    </message>
    <message>
        <source>Give the serial number: the logs and the record name the instrument by it.</source>
        <translation>请填写出厂编号：原始记录和检验记录都以它标识仪器。</translation>
    </message>
</context>
<context>
    <name>brakelab::ui::InstrumentLabels</name>
    <message>
        <source>Receiver</source>
        <translation>接收机</translation>
    </message>
    <message>
        <source>Pedal switch</source>
        <translation>踏板触发开关</translation>
    </message>
    <message>
        <source>Pedal force meter</source>
        <translation>踏板作用力计</translation>
    </message>
    <message>
        <source>Base station</source>
        <translation>基准站</translation>
    </message>
    <message>
        <source>valid</source>
        <translation>有效</translation>
    </message>
    <message>
        <source>expires soon</source>
        <translation>即将到期</translation>
    </message>
    <message>
        <source>expired</source>
        <translation>已过期</translation>
    </message>
    <message>
        <source>no certificate</source>
        <translation>无证书</translation>
    </message>
</context>
<context>
    <name>brakelab::ui::InstrumentsPage</name>
    <message>
        <source>The station&apos;s instruments and their calibration certificates (ISO/IEC 17025 6.4). Every log is evaluated with them: the receiver the log names (or the only one), the pedal device and the base station. A run measured with an instrument whose certificate has expired or is missing is not judged; the certified errors are the inputs of the uncertainty budget.</source>
        <translation>本站的仪器及其校准证书（ISO/IEC 17025 6.4）。每份原始记录都据此评价：记录中注明的接收机（或唯一的一台）、踏板装置和基准站。所用仪器的证书已过期或缺失时，该次制动不作判定；证书给出的误差作为不确定度评定的输入量。</translation>
    </message>
    <message>
        <source>Role</source>
        <translation>用途</translation>
    </message>
    <message>
        <source>Vendor and model</source>
        <translation>厂家与型号</translation>
    </message>
    <message>
        <source>Serial number</source>
        <translation>出厂编号</translation>
    </message>
    <message>
        <source>Certificate</source>
        <translation>证书</translation>
    </message>
    <message>
        <source>Laboratory</source>
        <translation>校准机构</translation>
    </message>
    <message>
        <source>Calibrated</source>
        <translation>校准日期</translation>
    </message>
    <message>
        <source>Valid until</source>
        <translation>有效期至</translation>
    </message>
    <message>
        <source>Status today</source>
        <translation>今日状态</translation>
    </message>
    <message>
        <source>Add…</source>
        <translation>添加…</translation>
    </message>
    <message>
        <source>Edit…</source>
        <translation>编辑…</translation>
    </message>
    <message>
        <source>Retire…</source>
        <translation>停用…</translation>
    </message>
    <message>
        <source>Import register…</source>
        <translation>导入仪器台账…</translation>
    </message>
    <message>
        <source>Export register…</source>
        <translation>导出仪器台账…</translation>
    </message>
    <message>
        <source>A retired instrument stays in the register, greyed, and is no longer chosen for a run (ISO/IEC 17025 6.4.13: the records of the tests it measured still name it).</source>
        <translation>停用的仪器仍保留在台账中（灰色显示），不再用于制动试验（ISO/IEC 17025 6.4.13：用它完成的检验记录仍注明该仪器）。</translation>
    </message>
    <message>
        <source>The register kept in the settings cannot be read (%1); it is kept as it is until another is imported or an instrument added.</source>
        <translation>设置中保存的仪器台账无法读取（%1）；在导入新台账或添加仪器之前保持原样。</translation>
    </message>
    <message>
        <source>retired on %1</source>
        <translation>%1 停用</translation>
    </message>
    <message>
        <source>Valid for %1 more days (until %2)</source>
        <translation>还有 %1 天有效（至 %2）</translation>
    </message>
    <message>
        <source>Calibrated only on %1</source>
        <translation>%1 才校准</translation>
    </message>
    <message>
        <source>Expired on %1</source>
        <translation>已于 %1 过期</translation>
    </message>
    <message>
        <source>No certificate number or no date of validity: runs measured with it are not judged.</source>
        <translation>无证书编号或无有效期：用它测得的制动不作判定。</translation>
    </message>
    <message>
        <source>%1 cannot be read: %2</source>
        <translation>无法读取 %1：%2</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1：%2</translation>
    </message>
    <message>
        <source>%1 cannot be written: %2</source>
        <translation>无法写入 %1：%2</translation>
    </message>
    <message>
        <source>Retire an instrument</source>
        <translation>停用仪器</translation>
    </message>
    <message>
        <source>%1 %2 (serial number %3) is retired on the day below. It stays in the register, greyed, and is no longer chosen for a run.</source>
        <translation>%1 %2（出厂编号 %3）自下列日期起停用。它仍保留在台账中（灰色显示），不再用于制动试验。</translation>
    </message>
    <message>
        <source>Retired on</source>
        <translation>停用日期</translation>
    </message>
    <message>
        <source>Import instrument register</source>
        <translation>导入仪器台账</translation>
    </message>
    <message>
        <source>Instrument registers (*.json)</source>
        <translation>仪器台账 (*.json)</translation>
    </message>
    <message>
        <source>Replace the %1 instruments of the register by those of %2?</source>
        <translation>用 %2 中的仪器替换台账中现有的 %1 台仪器吗？</translation>
    </message>
    <message>
        <source>Export instrument register</source>
        <translation>导出仪器台账</translation>
    </message>
    <message>
        <source>Changes made while the archive could not be reached are saved there at the next chance.</source>
        <translation>无法连接档案时所作的更改，将在下次连接时保存到档案。</translation>
    </message>
    <message>
        <source>The register of the station archive %1. What you change here is saved there when you press OK, as a new version of each instrument changed; earlier versions are kept.</source>
        <translation>本站档案 %1 中的仪器台账。在此所作的更改在按“确定”后保存到该档案，每台更改过的仪器保存为新的版本，以前的版本全部保留。</translation>
    </message>
    <message>
        <source>The register of the station server %1. Only a supervisor changes it (ISO/IEC 17025 6.4): you can look at it and export it.</source>
        <translation>本站服务器 %1 中的仪器台账。只有技术负责人可以更改（ISO/IEC 17025 6.4）：您可以查看和导出。</translation>
    </message>
    <message>
        <source>The station archive %1 holds no register yet: the one below is saved there when you press OK.</source>
        <translation>本站档案 %1 中还没有仪器台账：按“确定”后，下面的台账将保存到该档案。</translation>
    </message>
    <message>
        <source>The station archive %1 could not be read (%2). This is the copy kept on this computer; what you change is saved to the archive as soon as it can be reached.</source>
        <translation>无法读取本站档案 %1（%2）。这里显示的是本机保存的副本；所作的更改将在能够连接档案时保存到档案。</translation>
    </message>
</context>
<context>
    <name>brakelab::ui::Labels</name>
    <message>
        <source>Pedal event inside the data</source>
        <translation>制动踏板促动信号在数据内</translation>
    </message>
    <message>
        <source>Data update rate</source>
        <translation>数据更新速率</translation>
    </message>
    <message>
        <source>RTK fixed solution</source>
        <translation>RTK 固定解</translation>
    </message>
    <message>
        <source>No gap in the recording</source>
        <translation>记录无中断</translation>
    </message>
    <message>
        <source>Longitudinal acceleration before the pedal</source>
        <translation>踏板促动前纵向加速度</translation>
    </message>
    <message>
        <source>Yaw rate before the pedal</source>
        <translation>踏板促动前横摆角速度</translation>
    </message>
    <message>
        <source>Steady speed before the pedal</source>
        <translation>踏板促动前车速稳定</translation>
    </message>
    <message>
        <source>Vehicle came to a stop</source>
        <translation>车辆完全停止</translation>
    </message>
    <message>
        <source>Ambient temperature</source>
        <translation>环境温度</translation>
    </message>
    <message>
        <source>Wind speed</source>
        <translation>风速</translation>
    </message>
    <message>
        <source>Relative humidity</source>
        <translation>相对湿度</translation>
    </message>
    <message>
        <source>Braking performance (distance or MFDD)</source>
        <translation>制动性能（制动距离或 MFDD）</translation>
    </message>
    <message>
        <source>Corrected braking distance</source>
        <translation>修正制动距离</translation>
    </message>
    <message>
        <source>Mean fully developed deceleration</source>
        <translation>充分发出的平均减速度</translation>
    </message>
    <message>
        <source>Within the lane</source>
        <translation>未出线（虚拟车道内）</translation>
    </message>
    <message>
        <source>Brake coordination time</source>
        <translation>制动协调时间</translation>
    </message>
    <message>
        <source>Pass</source>
        <translation>合格</translation>
    </message>
    <message>
        <source>Fail</source>
        <translation>不合格</translation>
    </message>
    <message>
        <source>Not evaluable</source>
        <translation>无法评价</translation>
    </message>
    <message>
        <source>Invalid</source>
        <translation>无效</translation>
    </message>
    <message>
        <source>Not judged</source>
        <translation>未判定</translation>
    </message>
    <message>
        <source>The file could not be read.</source>
        <translation>无法读取该文件。</translation>
    </message>
    <message>
        <source>The file is not a log BrakeLab can read, or it is damaged.</source>
        <translation>该文件不是 BrakeLab 可读取的记录文件，或已损坏。</translation>
    </message>
    <message>
        <source>The file holds no usable GNSS epoch.</source>
        <translation>该文件中没有可用的 GNSS 测量点。</translation>
    </message>
    <message>
        <source>The file could not be read with these settings.</source>
        <translation>无法按当前设置读取该文件。</translation>
    </message>
    <message>
        <source>No braking run could be evaluated in this file.</source>
        <translation>该文件中没有可评价的制动过程。</translation>
    </message>
    <message>
        <source>Manual</source>
        <translation>手动</translation>
    </message>
    <message>
        <source>Automatic</source>
        <translation>自动</translation>
    </message>
    <message>
        <source>Other</source>
        <translation>其他</translation>
    </message>
    <message>
        <source>Not given</source>
        <translation>未填写</translation>
    </message>
    <message>
        <source>Hydraulic</source>
        <translation>液压制动</translation>
    </message>
    <message>
        <source>Air</source>
        <translation>气压制动</translation>
    </message>
    <message>
        <source>Articulated vehicle / road train</source>
        <translation>铰接车辆／汽车列车</translation>
    </message>
    <message>
        <source>unladen</source>
        <translation>空载</translation>
    </message>
    <message>
        <source>laden</source>
        <translation>满载</translation>
    </message>
    <message>
        <source>any load</source>
        <translation>任意载荷</translation>
    </message>
    <message>
        <source>%1, %2 (%3 km/h)</source>
        <translation>%1，%2（%3 km/h）</translation>
    </message>
    <message>
        <source> [unconfirmed]</source>
        <translation> [未核实]</translation>
    </message>
    <message>
        <source>ISO 15037-2 zero-phase low-pass</source>
        <translation>ISO 15037-2 零相位低通滤波</translation>
    </message>
    <message>
        <source>None (values as recorded)</source>
        <translation>无（按记录值）</translation>
    </message>
    <message>
        <source>Dual antenna</source>
        <translation>双天线定向</translation>
    </message>
    <message>
        <source>Course over ground (approximate)</source>
        <translation>对地航向（近似）</translation>
    </message>
    <message>
        <source>None</source>
        <translation>无</translation>
    </message>
    <message>
        <source>75 % of the prescribed MFDD</source>
        <translation>规定 MFDD 的 75%</translation>
    </message>
    <message>
        <source>75 % of the measured MFDD</source>
        <translation>本次测量 MFDD 的 75%</translation>
    </message>
    <message>
        <source>Loading was cancelled.</source>
        <translation>已取消载入。</translation>
    </message>
    <message>
        <source>%1 UTC (GPS week %2, %3 s)</source>
        <translation>%1 UTC（GPS 周 %2，周内秒 %3 s）</translation>
    </message>
    <message>
        <source>Pedal event at %1 lies after the last epoch (%2).</source>
        <translation>制动踏板促动信号（%1）晚于最后一个测量点（%2）。</translation>
    </message>
    <message>
        <source>Pedal event at %1 lies before the first usable epoch (%2).</source>
        <translation>制动踏板促动信号（%1）早于第一个可用测量点（%2）。</translation>
    </message>
    <message>
        <source>Pedal event at %1 falls into a gap in the epochs.</source>
        <translation>制动踏板促动信号（%1）位于测量数据的中断处。</translation>
    </message>
    <message>
        <source>The vehicle did not stop: the speed never fell below %1 after the pedal event (7.2.2).</source>
        <translation>车辆未完全停止：制动踏板促动后车速始终未低于 %1（7.2.2）。</translation>
    </message>
    <message>
        <source>Mean fully developed deceleration not evaluable: the speed never fell below 0.1 v_a0 (7.3).</source>
        <translation>充分发出的平均减速度无法评价：车速始终未低于 0.1 v_a0（7.3）。</translation>
    </message>
    <message>
        <source>The deceleration never reached 75 % of the prescribed MFDD (%1); the brake coordination time refers to the measured MFDD (7.4).</source>
        <translation>减速度始终未达到规定的充分发出的平均减速度（%1）的 75%；制动协调时间以本次测得的 MFDD 为基准（7.4）。</translation>
    </message>
    <message>
        <source>Brake coordination time t_r not evaluable (7.4).</source>
        <translation>制动协调时间 t_r 无法评价（7.4）。</translation>
    </message>
    <message>
        <source>No nominal braking speed given: corrected braking distance not evaluable (7.5).</source>
        <translation>未给定名义制动初速度：修正制动距离无法评价（7.5）。</translation>
    </message>
    <message>
        <source>Heading from course over ground: the heading at the stop is taken at the last epoch above %1; the yaw angle is approximate (7.6).</source>
        <translation>航向取自对地航向：停止时的航向取车速高于 %1 的最后一个测量点；横摆角为近似值（7.6）。</translation>
    </message>
    <message>
        <source>No heading at the pedal or at the stop: yaw angle not evaluable (7.6).</source>
        <translation>制动踏板促动时或停止时无航向数据：横摆角无法评价（7.6）。</translation>
    </message>
    <message>
        <source>Fewer than two epochs before the pedal: no braking baseline (7.7.1).</source>
        <translation>制动踏板促动前的测量点少于两个：无法确定制动行驶基线（7.7.1）。</translation>
    </message>
    <message>
        <source>Lane width, vehicle length or vehicle width not given: lane departure not evaluable (7.7.2).</source>
        <translation>未给定车道规定宽度、车辆长度或车辆宽度：车身出线量无法评价（7.7.2）。</translation>
    </message>
    <message>
        <source>Data update rate %1 is below %2.</source>
        <translation>数据更新速率 %1 低于 %2。</translation>
    </message>
    <message>
        <source>%1 of %2 epochs of the run are not RTK fixed.</source>
        <translation>本次制动的 %2 个测量点中有 %1 个不是 RTK 固定解。</translation>
    </message>
    <message>
        <source>The recording has a gap of %1.</source>
        <translation>记录中断 %1。</translation>
    </message>
    <message>
        <source>Only %1 recorded before the pedal event, %2 required.</source>
        <translation>制动踏板促动前仅记录了 %1，要求至少 %2。</translation>
    </message>
    <message>
        <source>Mean longitudinal acceleration before the pedal exceeds %1.</source>
        <translation>制动踏板促动前的平均纵向加速度超过 %1。</translation>
    </message>
    <message>
        <source>Mean yaw rate before the pedal exceeds %1.</source>
        <translation>制动踏板促动前的平均横摆角速度超过 %1。</translation>
    </message>
    <message>
        <source>No heading before the pedal.</source>
        <translation>制动踏板促动前无航向数据。</translation>
    </message>
    <message>
        <source>Speed before the pedal varies by more than ±%1.</source>
        <translation>制动踏板促动前车速波动超过 ±%1。</translation>
    </message>
    <message>
        <source>No data before the pedal.</source>
        <translation>制动踏板促动前无数据。</translation>
    </message>
    <message>
        <source>The vehicle did not come to a stop.</source>
        <translation>车辆未完全停止。</translation>
    </message>
    <message>
        <source>Braking distance or MFDD: one of the two suffices (GB 7258-2017 7.10.2).</source>
        <translation>制动距离与充分发出的平均减速度满足其一即可（GB 7258—2017 7.10.2）。</translation>
    </message>
    <message>
        <source>Line %1: %2</source>
        <translation>第 %1 行：%2</translation>
    </message>
    <message>
        <source>Byte offset %1: %2</source>
        <translation>字节偏移 %1：%2</translation>
    </message>
    <message>
        <source>Transverse slope of the test road</source>
        <translation>试验道路横向坡度</translation>
    </message>
    <message>
        <source>Longitudinal grade over any 50 m</source>
        <translation>任意 50 m 纵向坡度</translation>
    </message>
    <message>
        <source>Yaw rate steadiness before the pedal</source>
        <translation>踏板促动前横摆角速度稳定性</translation>
    </message>
    <message>
        <source>Mean speed of the two halves before the pedal</source>
        <translation>踏板促动前前后两段平均车速</translation>
    </message>
    <message>
        <source>The longitudinal grade of the %1 recorded exceeds %2 (5.2.2).</source>
        <translation>已记录的 %1 轨迹纵向坡度超过 %2（5.2.2）。</translation>
    </message>
    <message>
        <source>The longitudinal grade over 50 m exceeds %1 (5.2.2).</source>
        <translation>50 m 范围内纵向坡度超过 %1（5.2.2）。</translation>
    </message>
    <message>
        <source>Only %1 of track recorded: the grade is judged over that length instead of %2.</source>
        <translation>仅记录了 %1 轨迹：坡度按该长度评定，而非 %2。</translation>
    </message>
    <message>
        <source>The vehicle hardly moved: there is no track to judge the grade on.</source>
        <translation>车辆几乎未移动：没有可评定坡度的轨迹。</translation>
    </message>
    <message>
        <source>The yaw rate before the pedal fluctuates: its standard deviation exceeds %1 (ISO 15037-2 6.2.2).</source>
        <translation>踏板促动前横摆角速度波动：其标准差超过 %1（ISO 15037-2 6.2.2）。</translation>
    </message>
    <message>
        <source>The mean speeds of the first and second half of the steady driving differ by more than %1 (ISO 15037-2 6.2.2).</source>
        <translation>稳定行驶前半段与后半段的平均车速相差超过 %1（ISO 15037-2 6.2.2）。</translation>
    </message>
    <message>
        <source>Evaluated without the zero-phase filter of ISO 15037-2 4.3.5 (values as recorded).</source>
        <translation>未采用 ISO 15037-2 4.3.5 的零相位滤波（按记录值计算）。</translation>
    </message>
    <message>
        <source>Heading from course over ground instead of a dual antenna: the yaw angle is approximate.</source>
        <translation>方位角取自对地航向而非双天线定向：横摆角为近似值。</translation>
    </message>
    <message>
        <source>Main antenna %1 ahead of and %2 left of the vehicle centre, not at the centre (GB/T 44415-2024 6.2.3); the positions were converted to the centre.</source>
        <translation>主天线位于车辆中心前方 %1、左侧 %2，未放置在车辆中央（GB/T 44415—2024 6.2.3）；位置数据已换算到车辆中心。</translation>
    </message>
    <message>
        <source>Where no heading was recorded the antenna position could not be converted to the vehicle centre.</source>
        <translation>无方位角记录的数据段，天线位置无法换算到车辆中心。</translation>
    </message>
    <message>
        <source>The GB 7258-2017 limit row used is not confirmed against a primary copy of the standard.</source>
        <translation>所用 GB 7258—2017 限值行尚未与标准原文核实。</translation>
    </message>
    <message>
        <source>No environment data recorded: temperature, wind, humidity and transverse slope (5.1, 5.2.2).</source>
        <translation>未记录环境数据：环境温度、风速、相对湿度和横向坡度（5.1、5.2.2）。</translation>
    </message>
    <message>
        <source>failed</source>
        <translation>不符合</translation>
    </message>
    <message>
        <source>%1: not met</source>
        <translation>%1：不符合</translation>
    </message>
    <message>
        <source>%1 not met: %2</source>
        <translation>%1 不符合：%2</translation>
    </message>
    <message>
        <source>%1 not evaluable: %2</source>
        <translation>%1 无法评价：%2</translation>
    </message>
    <message>
        <source>%1 not recorded (GB/T 44415-2024 5.1, 5.2.2).</source>
        <translation>%1未记录（GB/T 44415—2024 5.1、5.2.2）。</translation>
    </message>
    <message>
        <source>%1 not met: %2, limit %3</source>
        <translation>%1 不符合：%2，限值 %3</translation>
    </message>
    <message>
        <source>Conditional pass</source>
        <translation>有条件合格</translation>
    </message>
    <message>
        <source>Conditional fail</source>
        <translation>有条件不合格</translation>
    </message>
    <message>
        <source>Receiver position noise</source>
        <translation>接收机位置噪声</translation>
    </message>
    <message>
        <source>Receiver height noise</source>
        <translation>接收机高程噪声</translation>
    </message>
    <message>
        <source>Receiver speed noise</source>
        <translation>接收机速度噪声</translation>
    </message>
    <message>
        <source>Receiver heading noise</source>
        <translation>接收机航向噪声</translation>
    </message>
    <message>
        <source>Pedal switch delay (5.4.2.3)</source>
        <translation>制动踏板开关延迟（5.4.2.3）</translation>
    </message>
    <message>
        <source>Speed MPE (Table 1)</source>
        <translation>速度最大允许误差（表 1）</translation>
    </message>
    <message>
        <source>Position MPE (Table 1)</source>
        <translation>位置最大允许误差（表 1）</translation>
    </message>
    <message>
        <source>Heading MPE (Table 1)</source>
        <translation>航向最大允许误差（表 1）</translation>
    </message>
    <message>
        <source>Time MPE (Table 1)</source>
        <translation>时间最大允许误差（表 1）</translation>
    </message>
    <message>
        <source>Processing (filter, interpolation)</source>
        <translation>数据处理（滤波、插值）</translation>
    </message>
    <message>
        <source>Epoch discretisation</source>
        <translation>历元离散化</translation>
    </message>
    <message>
        <source>law of propagation (GUM, JJF 1059.1-2012)</source>
        <translation>不确定度传播律（GUM，JJF 1059.1-2012）</translation>
    </message>
    <message>
        <source>Monte Carlo (JJF 1059.2-2012)</source>
        <translation>蒙特卡洛法（JJF 1059.2-2012）</translation>
    </message>
    <message>
        <source>not evaluated</source>
        <translation>未评定</translation>
    </message>
    <message>
        <source>guard band w = U (ILAC-G8:09/2019 4.2.2)</source>
        <translation>保护带 w = U（ILAC-G8:09/2019 4.2.2）</translation>
    </message>
    <message>
        <source>simple acceptance, shared risk (ILAC-G8:09/2019 4.2.1)</source>
        <translation>简单接受，风险共担（ILAC-G8:09/2019 4.2.1）</translation>
    </message>
    <message>
        <source>%1 not evaluable</source>
        <translation>%1无法评价</translation>
    </message>
    <message>
        <source>Pedal event outside the recorded data</source>
        <translation>制动踏板促动信号不在记录数据内</translation>
    </message>
    <message>
        <source>Did not stop (lowest speed %1)</source>
        <translation>未完全停止（最低车速 %1）</translation>
    </message>
    <message>
        <source>Gap of %1 in the recording (limit %2)</source>
        <translation>记录中断 %1（限值 %2）</translation>
    </message>
    <message>
        <source>Speed before the pedal varies by %1 (limit %2)</source>
        <translation>踏板促动前车速波动 %1（限值 %2）</translation>
    </message>
    <message>
        <source>Mean speeds of the two halves before the pedal differ by %1 (limit %2)</source>
        <translation>踏板促动前前后两段平均车速相差 %1（限值 %2）</translation>
    </message>
    <message>
        <source>%1 %2 (required %3)</source>
        <translation>%1 %2（要求 %3）</translation>
    </message>
    <message>
        <source>%1 %2 (limit %3)</source>
        <translation>%1 %2（限值 %3）</translation>
    </message>
    <message>
        <source>Leaves the lane by %1</source>
        <translation>出线 %1</translation>
    </message>
    <message>
        <source>Brake coordination time %1 (limit %2)</source>
        <translation>制动协调时间 %1（限值 %2）</translation>
    </message>
    <message>
        <source>Braking: S_norm %1 (limit %2), MFDD %3 (limit %4)</source>
        <translation>制动性能：S_norm %1（限值 %2），MFDD %3（限值 %4）</translation>
    </message>
    <message>
        <source>, </source>
        <extracomment>separator of a list (&quot;3 NMEA messages, 1 UBX message&quot;)</extracomment>
        <translation>，</translation>
    </message>
    <message numerus="yes">
        <source>%n %1 message(s)</source>
        <translation>
            <numerusform>%n 条 %1 报文</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n message(s) rejected</source>
        <translation>
            <numerusform>%n 条报文被拒收</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n byte(s) unrecognised</source>
        <translation>
            <numerusform>%n 字节无法识别</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n message(s) of a protocol this version does not decode</source>
        <translation>
            <numerusform>%n 条报文属于本版本不解码的协议</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n message(s) of other protocols ignored (format %1)</source>
        <translation>
            <numerusform>已忽略 %n 条其他协议的报文（格式 %1）</numerusform>
        </translation>
    </message>
    <message>
        <source>%1: %2; %3</source>
        <extracomment>what a receiver log held: &quot;5000 bytes: 3 NMEA messages; 1 message rejected, 4 bytes unrecognised&quot;</extracomment>
        <translation>%1：%2；%3</translation>
    </message>
    <message numerus="yes">
        <source>%n byte(s)</source>
        <translation>
            <numerusform>%n 字节</numerusform>
        </translation>
    </message>
    <message>
        <source>no receiver message</source>
        <translation>没有接收机报文</translation>
    </message>
    <message>
        <source>The file cannot be opened.</source>
        <translation>无法打开该文件。</translation>
    </message>
    <message>
        <source>The file does not exist: it was moved, renamed or deleted.</source>
        <translation>文件不存在：可能已被移动、重命名或删除。</translation>
    </message>
    <message>
        <source>This user may not read the file: check its permissions.</source>
        <translation>当前用户无权读取该文件：请检查文件权限。</translation>
    </message>
    <message>
        <source>The file could not be read to its end: the disk or the network drive may have failed.</source>
        <translation>无法完整读取该文件：磁盘或网络驱动器可能出现故障。</translation>
    </message>
    <message>
        <source>The file is empty (0 bytes).</source>
        <translation>文件是空的（0 字节）。</translation>
    </message>
    <message>
        <source>The run CSV is of version %1; this version of BrakeLab reads version 1.</source>
        <translation>该制动过程 CSV 为版本 %1；本版 BrakeLab 只能读取版本 1。</translation>
    </message>
    <message>
        <source>The pedal event line has no valid time: &apos;%1&apos;.</source>
        <translation>制动踏板促动信号行没有有效时间：“%1”。</translation>
    </message>
    <message>
        <source>The origin line needs latitude, longitude and height: &apos;%1&apos;.</source>
        <translation>原点行须包含纬度、经度和高度：“%1”。</translation>
    </message>
    <message>
        <source>Not a BrakeLab run CSV: its first line must be &apos;# brakelab-run 1&apos;.</source>
        <translation>不是 BrakeLab 制动过程 CSV：第一行必须是“# brakelab-run 1”。</translation>
    </message>
    <message>
        <source>The column header lacks the column &apos;%1&apos;.</source>
        <translation>列标题行缺少列“%1”。</translation>
    </message>
    <message>
        <source>The time goes backwards: %1 s after %2 s (line %3).</source>
        <translation>时间倒退：%2 s 之后出现 %1 s（第 %3 行）。</translation>
    </message>
    <message>
        <source>The run CSV has no column header line: the file is cut short.</source>
        <translation>制动过程 CSV 没有列标题行：文件不完整。</translation>
    </message>
    <message>
        <source>The file holds only blank lines.</source>
        <translation>文件中只有空行。</translation>
    </message>
    <message>
        <source>The run CSV holds no valid data row: the file is cut short or damaged.</source>
        <translation>制动过程 CSV 中没有有效数据行：文件不完整或已损坏。</translation>
    </message>
    <message>
        <source>No receiver message BrakeLab can decode was found (%1).</source>
        <translation>未找到 BrakeLab 能解码的接收机报文（%1）。</translation>
    </message>
    <message>
        <source>No epoch with a position or speed was decoded (%1 epochs; %2).</source>
        <translation>没有解码出带位置或速度的测量点（%1 个测量点；%2）。</translation>
    </message>
    <message>
        <source>Not a VBO file: no [data] section in its %1 lines.</source>
        <translation>不是 VBO 文件：%1 行中没有 [data] 段。</translation>
    </message>
    <message>
        <source>The VBO file has no readable data row (%1 rows rejected).</source>
        <translation>VBO 文件中没有可读的数据行（%1 行被拒收）。</translation>
    </message>
    <message>
        <source>The log holds fewer than two epochs with a time.</source>
        <translation>记录中带时间的测量点少于两个。</translation>
    </message>
    <message>
        <source>The log holds fewer than two epochs with time, position and speed.</source>
        <translation>记录中同时带时间、位置和速度的测量点少于两个。</translation>
    </message>
    <message>
        <source>The recording folder %1 cannot be created.</source>
        <translation>无法创建记录文件夹 %1。</translation>
    </message>
    <message>
        <source>%1 holds a recording that was not closed cleanly: recover it, or record into another folder.</source>
        <translation>%1 中有一次未正常结束的记录：请先恢复它，或记录到其他文件夹。</translation>
    </message>
    <message>
        <source>%1 already holds a recording: record into another folder.</source>
        <translation>%1 中已有一次记录：请记录到其他文件夹。</translation>
    </message>
    <message>
        <source>The journal file %1 cannot be created: check that the folder can be written and the disk is not full.</source>
        <translation>无法创建原始数据日志文件 %1：请检查该文件夹是否可写、磁盘是否已满。</translation>
    </message>
    <message>
        <source>%1 cannot be written.</source>
        <translation>无法写入 %1。</translation>
    </message>
    <message>
        <source>The received bytes could not be written to the journal: check that the disk is not full.</source>
        <translation>收到的数据无法写入原始数据日志：请检查磁盘是否已满。</translation>
    </message>
    <message>
        <source>%1 UTC</source>
        <comment>a UTC date and time of day, or a time of day</comment>
        <translation>%1 UTC</translation>
    </message>
    <message>
        <source> or </source>
        <translation> 或 </translation>
    </message>
    <message>
        <source>The file is not valid JSON: it is damaged or cut short.</source>
        <translation>该文件不是有效的 JSON 文件：文件已损坏或不完整。</translation>
    </message>
    <message>
        <source>The file holds JSON, but no BrakeLab session.</source>
        <translation>该文件虽是 JSON 格式，但不是 BrakeLab 会话。</translation>
    </message>
    <message>
        <source>The file is not a BrakeLab session: it lacks the mark of a session file.</source>
        <translation>该文件不是 BrakeLab 会话：缺少会话文件的格式标识。</translation>
    </message>
    <message>
        <source>The session file is of version %1; this version of BrakeLab reads session files up to version %2.</source>
        <translation>会话文件的版本为 %1；本版本 BrakeLab 最高只能读取版本 %2 的会话文件。</translation>
    </message>
    <message>
        <source>%1 is not a date and time (ISO 8601, e.g. 2025-03-14T09:30:00).</source>
        <translation>%1 不是日期和时间（应为 ISO 8601 格式，如 2025-03-14T09:30:00）。</translation>
    </message>
    <message>
        <source>%1 must be a number or empty.</source>
        <translation>%1 必须是数值或空值。</translation>
    </message>
    <message>
        <source>%1 must be a number.</source>
        <translation>%1 必须是数值。</translation>
    </message>
    <message>
        <source>%1 must be a whole number, 0 or more.</source>
        <translation>%1 必须是不小于 0 的整数。</translation>
    </message>
    <message>
        <source>%1 must be yes or no (true or false).</source>
        <translation>%1 必须是“是”或“否”。</translation>
    </message>
    <message>
        <source>%1 must be text.</source>
        <translation>%1 必须是文字。</translation>
    </message>
    <message>
        <source>%1 must be a group of values ({…}).</source>
        <translation>%1 必须是一组数据（{…}）。</translation>
    </message>
    <message>
        <source>%1 must be a group of values ({…}) or empty.</source>
        <translation>%1 必须是一组数据（{…}）或空值。</translation>
    </message>
    <message>
        <source>%1 must be a list ([…]).</source>
        <translation>%1 必须是列表（[…]）。</translation>
    </message>
    <message>
        <source>%1 must be one of: %2.</source>
        <translation>%1 只能取以下值之一：%2。</translation>
    </message>
    <message>
        <source>%1 holds the unknown key &apos;%2&apos;.</source>
        <translation>%1 中有未知的键“%2”。</translation>
    </message>
    <message>
        <source>%1 lists more than %2 axles.</source>
        <translation>%1 中列出的车轴超过 %2 根。</translation>
    </message>
    <message>
        <source>%1 needs a valid latitude, longitude and height of the base station.</source>
        <translation>%1 需要有效的基准站纬度、经度和高度。</translation>
    </message>
    <message>
        <source>%1 is not a valid measurement uncertainty budget.</source>
        <translation>%1 不是有效的测量不确定度预算。</translation>
    </message>
    <message>
        <source>Log file %1 of the session is of an unknown format.</source>
        <translation>会话中的第 %1 个记录文件格式未知。</translation>
    </message>
    <message>
        <source>The data embedded for log file %1 of the session are of an unknown encoding.</source>
        <translation>会话中第 %1 个记录文件的内嵌数据编码未知。</translation>
    </message>
    <message>
        <source>The data embedded for log file %1 of the session are damaged.</source>
        <translation>会话中第 %1 个记录文件的内嵌数据已损坏。</translation>
    </message>
    <message>
        <source>Log file %1 of the session has no SHA-256.</source>
        <translation>会话中第 %1 个记录文件缺少 SHA-256。</translation>
    </message>
    <message>
        <source>The data embedded for log file %1 of the session do not match their SHA-256: they were changed.</source>
        <translation>会话中第 %1 个记录文件的内嵌数据与其 SHA-256 不一致：数据已被改动。</translation>
    </message>
    <message>
        <source>Log file %1 of the session has neither embedded data nor a path to its file.</source>
        <translation>会话中第 %1 个记录文件既无内嵌数据，也无文件路径。</translation>
    </message>
    <message>
        <source>Only an archive server is initialised (postgresql://USER@HOST[:PORT]/DBNAME); a folder archive is created by its first save.</source>
        <translation>只有档案服务器需要初始化（postgresql://登录账号@主机[:端口]/数据库）；文件夹档案在第一次保存时自动创建。</translation>
    </message>
    <message>
        <source>Roles are held by an archive server; a folder archive has none.</source>
        <translation>角色只存在于档案服务器上；文件夹档案没有角色。</translation>
    </message>
    <message>
        <source>Unknown role &apos;%1&apos;: operator, supervisor or auditor.</source>
        <translation>未知角色“%1”：只能是检验员、主管或审核员。</translation>
    </message>
    <message>
        <source>The server %1 has no login &apos;%2&apos;: its administrator creates it first.</source>
        <translation>服务器 %1 上没有登录账号“%2”：请管理员先创建该账号。</translation>
    </message>
    <message>
        <source>The archive server %1 does not let the login %2 do this: it needs the role %3.</source>
        <translation>档案服务器 %1 不允许登录账号 %2 执行此操作：需要 %3 角色。</translation>
    </message>
    <message>
        <source>%1 is a file; an archive is a folder holding %2.</source>
        <translation>%1 是一个文件；档案应是存放 %2 的文件夹。</translation>
    </message>
    <message>
        <source>The archive folder %1 cannot be created.</source>
        <translation>无法创建档案文件夹 %1。</translation>
    </message>
    <message>
        <source>The archive folder %1 is read-only: tests cannot be saved there.</source>
        <translation>档案文件夹 %1 为只读：无法在其中保存检验。</translation>
    </message>
    <message>
        <source>There is no archive in %1.</source>
        <translation>%1 中没有档案。</translation>
    </message>
    <message>
        <source>%1 has no valid schema version.</source>
        <translation>%1 没有有效的数据库结构版本。</translation>
    </message>
    <message>
        <source>%1 is not a BrakeLab archive or is damaged.</source>
        <translation>%1 不是 BrakeLab 档案，或已损坏。</translation>
    </message>
    <message>
        <source>The archive %1 has schema version %2; this BrakeLab %4 reads up to version %3.</source>
        <translation>档案 %1 的数据库结构版本为 %2；本 BrakeLab %4 最高只能读取版本 %3。</translation>
    </message>
    <message>
        <source>The database %1 holds no BrakeLab archive yet: its administrator creates it first.</source>
        <translation>数据库 %1 中还没有 BrakeLab 档案：请管理员先创建档案。</translation>
    </message>
    <message>
        <source>The archive %1 has schema version %2: its administrator upgrades it to version %3.</source>
        <translation>档案 %1 的数据库结构版本为 %2：请管理员将其升级到版本 %3。</translation>
    </message>
    <message>
        <source>%1 holds no archive (opened read-only: none can be created).</source>
        <translation>%1 中没有档案（以只读方式打开，无法新建）。</translation>
    </message>
    <message>
        <source>The archive %1 has schema version %2 and must be upgraded to version %3, which needs write access.</source>
        <translation>档案 %1 的数据库结构版本为 %2，须升级到版本 %3，这需要写入权限。</translation>
    </message>
    <message>
        <source>%1 is a database, but not a BrakeLab archive.</source>
        <translation>%1 是数据库，但不是 BrakeLab 档案。</translation>
    </message>
    <message>
        <source>The file %1 has an unknown role &apos;%2&apos;.</source>
        <translation>文件 %1 的用途“%2”未知。</translation>
    </message>
    <message>
        <source>&apos;%1&apos; is not a file name.</source>
        <translation>“%1”不是文件名。</translation>
    </message>
    <message>
        <source>The file %1 has no SHA-256.</source>
        <translation>文件 %1 缺少 SHA-256。</translation>
    </message>
    <message>
        <source>A test needs at least one log file.</source>
        <translation>一项检验至少需要一个记录文件。</translation>
    </message>
    <message>
        <source>%1 log files but %2 results.</source>
        <translation>有 %1 个记录文件，却有 %2 份结果。</translation>
    </message>
    <message>
        <source>The file %1 cannot be read.</source>
        <translation>无法读取文件 %1。</translation>
    </message>
    <message>
        <source>The file %1 has %2 bytes, but %3 were declared.</source>
        <translation>文件 %1 有 %2 字节，但登记的是 %3 字节。</translation>
    </message>
    <message>
        <source>The file %1 changed after it was read: its SHA-256 differs.</source>
        <translation>文件 %1 在读取后已被修改：其 SHA-256 不一致。</translation>
    </message>
    <message>
        <source>Test %1 holds no printed record.</source>
        <translation>检验 %1 没有已打印的检验记录。</translation>
    </message>
    <message>
        <source>The archive %1 is open read-only.</source>
        <translation>档案 %1 以只读方式打开。</translation>
    </message>
    <message>
        <source>The archive has no test %1.</source>
        <translation>档案中没有检验 %1。</translation>
    </message>
    <message>
        <source>Test %1 was replaced by test %2: amend test %2.</source>
        <translation>检验 %1 已被检验 %2 取代：请更正检验 %2。</translation>
    </message>
    <message>
        <source>Test %1 is void and cannot be amended.</source>
        <translation>检验 %1 已作废，不能更正。</translation>
    </message>
    <message>
        <source>A test is voided with a reason.</source>
        <translation>作废检验必须填写原因。</translation>
    </message>
    <message>
        <source>Test %1 was replaced by test %2: void test %2.</source>
        <translation>检验 %1 已被检验 %2 取代：请作废检验 %2。</translation>
    </message>
    <message>
        <source>Test %1 was voided on %2 by %3.</source>
        <translation>检验 %1 已于 %2 由 %3 作废。</translation>
    </message>
    <message>
        <source>The archived content of test %1 is damaged (not JSON).</source>
        <translation>检验 %1 的存档内容已损坏（不是 JSON）。</translation>
    </message>
    <message>
        <source>The archive %1 does not hold the file %2 (SHA-256 %3).</source>
        <translation>档案 %1 中没有文件 %2（SHA-256 %3）。</translation>
    </message>
    <message>
        <source>The file %1 in the archive %2 does not match its SHA-256.</source>
        <translation>档案 %2 中的文件 %1 与其 SHA-256 不一致。</translation>
    </message>
    <message>
        <source>The folder %1 cannot be created.</source>
        <translation>无法创建文件夹 %1。</translation>
    </message>
    <message>
        <source>The file %1 cannot be written.</source>
        <translation>无法写入文件 %1。</translation>
    </message>
    <message>
        <source>Sync uploads a folder archive to an archive server.</source>
        <translation>同步是把文件夹档案上传到档案服务器。</translation>
    </message>
    <message>
        <source>The archive %1 is read-only: its tests cannot be marked as synced.</source>
        <translation>档案 %1 为只读：无法把其中的检验标记为已同步。</translation>
    </message>
    <message>
        <source>The server holds test %1 with other content.</source>
        <translation>服务器上的检验 %1 内容与本地不同。</translation>
    </message>
    <message>
        <source>The version it replaces is not on the server.</source>
        <translation>它所取代的版本不在服务器上。</translation>
    </message>
    <message>
        <source>The test it voids is not on the server.</source>
        <translation>它所作废的检验不在服务器上。</translation>
    </message>
    <message>
        <source>The disk of the archive is full: %1 cannot be written; nothing was saved.</source>
        <translation>档案所在磁盘已满：无法写入 %1；未保存任何内容。</translation>
    </message>
    <message>
        <source>The archive&apos;s file store cannot be written (read-only): %1; nothing was saved.</source>
        <translation>档案的文件存储无法写入（只读）：%1；未保存任何内容。</translation>
    </message>
    <message>
        <source>Nothing can be written into %1.</source>
        <translation>无法在 %1 中写入文件。</translation>
    </message>
    <message>
        <source>%1 cannot be made read-only.</source>
        <translation>无法将 %1 设为只读。</translation>
    </message>
    <message>
        <source>%1 cannot be stored.</source>
        <translation>无法存储 %1。</translation>
    </message>
    <message>
        <source>&apos;%1&apos; is not a SHA-256.</source>
        <translation>“%1”不是 SHA-256。</translation>
    </message>
    <message>
        <source>The store folder %1 cannot be created.</source>
        <translation>无法创建文件存储文件夹 %1。</translation>
    </message>
    <message>
        <source>The data changed after they were read: their SHA-256 is no longer %1.</source>
        <translation>数据在读取后已被修改：其 SHA-256 已不再是 %1。</translation>
    </message>
    <message>
        <source>%1 changed after it was read: its SHA-256 is no longer %2.</source>
        <translation>%1 在读取后已被修改：其 SHA-256 已不再是 %2。</translation>
    </message>
    <message>
        <source>The file %1 is missing from the store.</source>
        <translation>文件存储中缺少文件 %1。</translation>
    </message>
    <message>
        <source>%1 does not match its SHA-256: it was changed.</source>
        <translation>%1 与其 SHA-256 不一致：文件已被改动。</translation>
    </message>
    <message>
        <source>The database driver %1 is not installed (package %2).</source>
        <translation>未安装数据库驱动 %1（软件包 %2）。</translation>
    </message>
    <message>
        <source>The archive server %1 did not accept the login without its password (put it in ~/.pgpass or PGPASSWORD).</source>
        <translation>档案服务器 %1 不接受无密码的登录（请将密码写入 ~/.pgpass 或 PGPASSWORD）。</translation>
    </message>
    <message>
        <source>The archive server %1 refuses this.</source>
        <translation>档案服务器 %1 拒绝了此操作。</translation>
    </message>
    <message>
        <source>The archive server %1 stayed busy with other saves; nothing was saved.</source>
        <translation>档案服务器 %1 一直忙于其他保存；未保存任何内容。</translation>
    </message>
    <message>
        <source>The disk of the archive server %1 is full; nothing was saved.</source>
        <translation>档案服务器 %1 的磁盘已满；未保存任何内容。</translation>
    </message>
    <message>
        <source>The archive on %1 is open read-only; nothing was saved.</source>
        <translation>%1 上的档案以只读方式打开；未保存任何内容。</translation>
    </message>
    <message>
        <source>The archive server %1 reports damaged data.</source>
        <translation>档案服务器 %1 报告数据已损坏。</translation>
    </message>
    <message>
        <source>%1 holds no BrakeLab archive.</source>
        <translation>%1 上没有 BrakeLab 档案。</translation>
    </message>
    <message>
        <source>The archive server %1 cannot be reached: check the network and the address.</source>
        <translation>无法连接档案服务器 %1：请检查网络和地址。</translation>
    </message>
    <message>
        <source>The archive server %1 reported an error.</source>
        <translation>档案服务器 %1 报告了错误。</translation>
    </message>
    <message>
        <source>The disk of the archive %1 is full; nothing was saved.</source>
        <translation>档案 %1 所在磁盘已满；未保存任何内容。</translation>
    </message>
    <message>
        <source>The archive %1 cannot be written (read-only); nothing was saved.</source>
        <translation>档案 %1 无法写入（只读）；未保存任何内容。</translation>
    </message>
    <message>
        <source>The archive %1 stayed locked by another program; nothing was saved.</source>
        <translation>档案 %1 一直被其他程序锁定；未保存任何内容。</translation>
    </message>
    <message>
        <source>The archive database %1 is damaged.</source>
        <translation>档案数据库 %1 已损坏。</translation>
    </message>
    <message>
        <source>%1 is not a BrakeLab archive.</source>
        <translation>%1 不是 BrakeLab 档案。</translation>
    </message>
    <message>
        <source>The archive database %1 reported an error.</source>
        <translation>档案数据库 %1 报告了错误。</translation>
    </message>
    <message>
        <source>This version of BrakeLab has no statement for the database driver %1.</source>
        <translation>本版本 BrakeLab 没有适用于数据库驱动 %1 的语句。</translation>
    </message>
    <message>
        <source>%1 is open read-only.</source>
        <translation>%1 以只读方式打开。</translation>
    </message>
    <message>
        <source>&apos;%1&apos; is not an archive server address; the form is postgresql://USER@HOST[:PORT]/DBNAME.</source>
        <translation>“%1”不是档案服务器地址；格式为 postgresql://登录账号@主机[:端口]/数据库。</translation>
    </message>
    <message>
        <source>The archive server address must not hold the password: put it in ~/.pgpass (or PGPASSWORD), or let BrakeLab ask for it.</source>
        <translation>档案服务器地址中不得包含密码：请将密码写入 ~/.pgpass（或 PGPASSWORD），或由 BrakeLab 询问。</translation>
    </message>
    <message>
        <source>The signing library could not be initialised.</source>
        <translation>无法初始化签名库。</translation>
    </message>
    <message>
        <source>%1 exists already: a station key is never overwritten.</source>
        <translation>%1 已存在：本站密钥从不覆盖。</translation>
    </message>
    <message>
        <source>The public key file of the station key %1 cannot be written.</source>
        <translation>无法写入本站密钥 %1 的公钥文件。</translation>
    </message>
    <message>
        <source>There is no station key %1.</source>
        <translation>本站密钥 %1 不存在。</translation>
    </message>
    <message>
        <source>The station key %1 belongs to another user: only its owner uses it.</source>
        <translation>本站密钥 %1 属于其他用户：只有其所有者才能使用。</translation>
    </message>
    <message>
        <source>The station key %1 can be read or changed by other users: make it readable by its owner only.</source>
        <translation>其他用户可以读取或修改本站密钥 %1：请将其设为仅所有者可读。</translation>
    </message>
    <message>
        <source>%1 is not a BrakeLab station key.</source>
        <translation>%1 不是 BrakeLab 本站密钥。</translation>
    </message>
    <message>
        <source>No speed: of %1 epochs with a time, %2 have a position but only %3 a speed over ground. A braking run needs the receiver&apos;s speed at every epoch. BrakeLab can still convert the positions to a run CSV (brakelab-cli convert).</source>
        <translation>没有车速：%1 个带时间的测量点中，%2 个有位置，但只有 %3 个有对地速度。评价制动过程需要每个测量点都有接收机测得的车速。BrakeLab 仍可将这些位置转换为制动过程 CSV（brakelab-cli convert）。</translation>
    </message>
    <message>
        <source>No speed: of %1 epochs with a time, %2 have a position but only %3 a speed over ground (%4). A braking run needs the receiver&apos;s speed at every epoch. BrakeLab can still convert the positions to a run CSV (brakelab-cli convert).</source>
        <translation>没有车速：%1 个带时间的测量点中，%2 个有位置，但只有 %3 个有对地速度（%4）。评价制动过程需要每个测量点都有接收机测得的车速。BrakeLab 仍可将这些位置转换为制动过程 CSV（brakelab-cli convert）。</translation>
    </message>
    <message>
        <source>No position: of %1 epochs with a time, only %2 have a position (%3 have a speed). A braking run needs both at every epoch.</source>
        <translation>没有位置：%1 个带时间的测量点中，只有 %2 个有位置（%3 个有车速）。评价制动过程需要每个测量点都有位置和车速。</translation>
    </message>
    <message>
        <source>No GGA sentence: %2 of %1 epochs have the time, position and speed of RMC, but the fix quality (RTK fixed) and the height come from GGA, which the log does not hold. Record GGA together with RMC. BrakeLab can still convert the horizontal track to a run CSV (brakelab-cli convert).</source>
        <translation>没有 GGA 语句：%1 个测量点中有 %2 个带有 RMC 的时间、位置和车速，但定位质量（RTK 固定解）和高程来自 GGA，而记录中没有 GGA。请同时记录 GGA 和 RMC。BrakeLab 仍可将水平轨迹转换为制动过程 CSV（brakelab-cli convert）。</translation>
    </message>
    <message>
        <source>No height: %2 of %1 epochs have a time, a horizontal position and a speed, but none has a height. BrakeLab can still convert the horizontal track to a run CSV (brakelab-cli convert).</source>
        <translation>没有高程：%1 个测量点中有 %2 个带有时间、水平位置和车速，但都没有高程。BrakeLab 仍可将水平轨迹转换为制动过程 CSV（brakelab-cli convert）。</translation>
    </message>
    <message>
        <source>S_norm is corrected to %1, but the GB 7258 distance limit holds at %2: the distance is not judged (set the nominal braking speed to %2, or choose the preset of that speed).</source>
        <translation>S_norm 修正到 %1，而 GB 7258 的制动距离限值对应 %2：制动距离不作判定（请将名义制动初速度设为 %2，或选择该速度的限值预设）。</translation>
    </message>
    <message>
        <source>The initial braking speed %1 differs from the nominal %2 by more than 5 %: the vehicle did not brake at the nominal speed (6.3.4).</source>
        <translation>制动初速度 %1 与名义制动初速度 %2 相差超过 5%：车辆未在名义制动初速度下制动（6.3.4）。</translation>
    </message>
    <message>
        <source>Corrected braking distance not evaluable: the initial braking speed v_a0 = %1 is more than 5 % from the nominal braking speed v&apos;0 = %2 (allowed %3 to %4; 6.3.4, 7.5).</source>
        <translation>修正制动距离无法评价：制动初速度 v_a0 = %1 与名义制动初速度 v&apos;0 = %2 相差超过 5%（允许 %3～%4；6.3.4、7.5）。</translation>
    </message>
    <message>
        <source>No prescribed MFDD (no limit preset): the brake coordination time refers to 75 % of the measured MFDD %1 (7.4).</source>
        <translation>没有规定的充分发出的平均减速度（未选择限值）：制动协调时间以本次测得的 MFDD %1 的 75% 为基准（7.4）。</translation>
    </message>
    <message>
        <source>bad checksum</source>
        <translation>校验和错误</translation>
    </message>
    <message>
        <source>no checksum</source>
        <translation>缺少校验和</translation>
    </message>
    <message>
        <source>cut short</source>
        <translation>不完整</translation>
    </message>
    <message>
        <source>too long</source>
        <translation>过长</translation>
    </message>
    <message>
        <source>malformed</source>
        <translation>格式错误</translation>
    </message>
    <message>
        <source>This is not a VBOX .vbb file: it does not begin with “VBB”.</source>
        <translation>该文件不是 VBOX .vbb 文件：其开头不是“VBB”。</translation>
    </message>
    <message>
        <source>The VBB file is of format version %1, which this version does not know (it reads versions 1 and 2).</source>
        <translation>该 VBB 文件的格式版本为 %1，本版本不支持（可读取版本 1 和 2）。</translation>
    </message>
    <message>
        <source>A record of type %1 in the VBB file claims more than %2 bytes: the file is damaged here.</source>
        <translation>VBB 文件中类型为 %1 的记录声明长度超过 %2 字节：文件在此处已损坏。</translation>
    </message>
    <message>
        <source>A sample of channel group %1, which the VBB file never defines: the file is damaged here.</source>
        <translation>采样属于通道组 %1，但 VBB 文件中没有定义该通道组：文件在此处已损坏。</translation>
    </message>
    <message>
        <source>The VBB header item “%1” has value type %2, whose size is not known: the file is damaged or of a newer kind.</source>
        <translation>VBB 文件头条目“%1”的值类型为 %2，其长度未知：文件已损坏或为更新的格式。</translation>
    </message>
    <message>
        <source>A binary block of the VBB file has value type %1 (13 expected): the file is damaged here.</source>
        <translation>VBB 文件中的二进制块值类型为 %1（应为 13）：文件在此处已损坏。</translation>
    </message>
    <message>
        <source>The VBB file holds a record of type %1, which this version does not know: the file is damaged or of a newer kind.</source>
        <translation>VBB 文件含有类型为 %1 的记录，本版本不认识：文件已损坏或为更新的格式。</translation>
    </message>
    <message>
        <source>Channel group %1 of the VBB file names channel %2, which the file never defines.</source>
        <translation>VBB 文件的通道组 %1 引用了通道 %2，但文件中没有定义该通道。</translation>
    </message>
    <message>
        <source>The VBB channel “%1” has value type %2, which a sample cannot hold.</source>
        <translation>VBB 通道“%1”的值类型为 %2，采样中无法容纳该类型。</translation>
    </message>
    <message>
        <source>Channel group %1 of the VBB file has no channels.</source>
        <translation>VBB 文件的通道组 %1 不含任何通道。</translation>
    </message>
    <message>
        <source>The VBB file ends inside its header (%1 bytes): it was cut short.</source>
        <translation>VBB 文件在文件头中途结束（%1 字节）：文件不完整。</translation>
    </message>
    <message>
        <source>The VBB file ends inside a record (type %1, %2 bytes of it): it was cut short; the samples before are kept.</source>
        <translation>VBB 文件在记录中途结束（类型 %1，已有 %2 字节）：文件不完整；此前的采样均已保留。</translation>
    </message>
    <message>
        <source>The VBB file holds no sample with time, latitude and longitude (%1 samples of other channel groups, %2 rejected).</source>
        <translation>VBB 文件中没有同时含时间、纬度和经度的采样（其他通道组采样 %1 个，拒收 %2 个）。</translation>
    </message>
    <message>
        <source>%1 messages are not decoded by this version; they are skipped.</source>
        <translation>本版本不解码 %1 报文，已跳过。</translation>
    </message>
    <message>
        <source>%1 frame rejected: %2 (%3 bytes).</source>
        <extracomment>a receiver frame rejected by the framer: protocol, reason, length</extracomment>
        <translation>%1 帧被拒收：%2（%3 字节）。</translation>
    </message>
    <message>
        <source>%1 unrecognised bytes skipped.</source>
        <translation>跳过了 %1 个无法识别的字节。</translation>
    </message>
    <message>
        <source>%1 %2 frames ignored: the log was read as %3.</source>
        <translation>忽略了 %1 个 %2 帧：该记录按 %3 格式读取。</translation>
    </message>
    <message>
        <source>%1 further warnings are not listed.</source>
        <translation>另有 %1 条提示未列出。</translation>
    </message>
    <message>
        <source>%1 message rejected: the %2 block has %3 bytes, at least %4 expected.</source>
        <translation>%1 报文被拒收：%2 数据块仅 %3 字节，至少应有 %4 字节。</translation>
    </message>
    <message>
        <source>%1 message rejected: the %2 payload has %3 bytes, %4 expected.</source>
        <translation>%1 报文被拒收：%2 数据长度为 %3 字节，应为 %4 字节。</translation>
    </message>
    <message>
        <source>%1 message rejected: the ExtEvent offset of %2 s is implausible.</source>
        <translation>%1 报文被拒收：ExtEvent 时间偏移 %2 s 不合理。</translation>
    </message>
    <message>
        <source>%1 message rejected: its length field %2 does not match the block of %3 bytes.</source>
        <translation>%1 报文被拒收：长度字段 %2 与 %3 字节的数据块不符。</translation>
    </message>
    <message>
        <source>%1 message rejected: its length field %2 does not match the frame of %3 bytes.</source>
        <translation>%1 报文被拒收：长度字段 %2 与 %3 字节的帧不符。</translation>
    </message>
    <message>
        <source>%1 message rejected: its time stamp (week %2, %3 ms) is implausible.</source>
        <translation>%1 报文被拒收：时间戳（第 %2 周，%3 ms）不合理。</translation>
    </message>
    <message>
        <source>%1 message rejected: the %4-byte body of %2 (id %3) cannot be read.</source>
        <translation>%1 报文被拒收：%2（编号 %3）的 %4 字节报文体无法解析。</translation>
    </message>
    <message>
        <source>%1 message rejected: MARK%2TIME at week %3, %4 s (offset %5 s) is implausible.</source>
        <translation>%1 报文被拒收：MARK%2TIME 的时间（第 %3 周，%4 s，偏移 %5 s）不合理。</translation>
    </message>
    <message>
        <source>%1 message rejected: its log header is malformed.</source>
        <translation>%1 报文被拒收：日志头格式错误。</translation>
    </message>
    <message>
        <source>%1 message rejected: bad CRC.</source>
        <translation>%1 报文被拒收：CRC 校验错误。</translation>
    </message>
    <message>
        <source>%1 message rejected: its log header is malformed or cut short.</source>
        <translation>%1 报文被拒收：日志头格式错误或不完整。</translation>
    </message>
    <message>
        <source>%1 message rejected: the %2 time of week %3 ms is beyond one week.</source>
        <translation>%1 报文被拒收：%2 的周内时 %3 ms 超过一周。</translation>
    </message>
    <message>
        <source>%1 message rejected: NAV-RELPOSNED version %2 with %3 payload bytes (version 0 with 40 or version 1 with 64 expected).</source>
        <translation>%1 报文被拒收：NAV-RELPOSNED 版本 %2、数据 %3 字节（应为版本 0 含 40 字节或版本 1 含 64 字节）。</translation>
    </message>
    <message>
        <source>%1 message rejected: the TIM-TM2 rising edge at week %2, %3 ms + %4 ns is implausible.</source>
        <translation>%1 报文被拒收：TIM-TM2 上升沿时间（第 %2 周，%3 ms + %4 ns）不合理。</translation>
    </message>
    <message>
        <source>%1 message rejected: TIM-TM2 with the reserved time base 3.</source>
        <translation>%1 报文被拒收：TIM-TM2 使用了保留的时间基准 3。</translation>
    </message>
    <message>
        <source>%1 message rejected: a frame of %2 bytes is too short.</source>
        <translation>%1 报文被拒收：%2 字节的帧过短。</translation>
    </message>
    <message>
        <source>SBF ExtEvent without a receiver clock bias (no PVT in the last 10 minutes): the event is taken in receiver time.</source>
        <translation>SBF ExtEvent 缺少接收机钟差（最近 10 分钟内无 PVT）：事件按接收机时间取用。</translation>
    </message>
    <message>
        <source>UBX TIM-TM2 EXTINT%1: the edge count jumped from %2 to %3; %4 rising edge(s) were missed.</source>
        <translation>UBX TIM-TM2 EXTINT%1：边沿计数由 %2 跳至 %3，漏记 %4 个上升沿。</translation>
    </message>
    <message>
        <source>UBX TIM-TM2 in UTC before the stream gave GPS−UTC: %1 s assumed.</source>
        <translation>UBX TIM-TM2 为 UTC 时间，而数据流尚未给出 GPS−UTC：按 %1 s 计。</translation>
    </message>
    <message>
        <source>The UBX TIM-TM2 time base is receiver time; it is taken as GPS time.</source>
        <translation>UBX TIM-TM2 的时间基准为接收机时间，按 GPS 时间取用。</translation>
    </message>
    <message>
        <source>The UBX stream has no GPS week or UTC date: times are GPS seconds of day.</source>
        <translation>UBX 数据流中没有 GPS 周或 UTC 日期：时间按 GPS 日内秒计。</translation>
    </message>
    <message>
        <source>NovAtel event input %1: no MARK%1TIME in the stream; the events are taken from the MARK%1POS header times.</source>
        <translation>NovAtel 事件输入 %1：数据流中没有 MARK%1TIME，事件时间取自 MARK%1POS 的日志头时间。</translation>
    </message>
    <message>
        <source>NovAtel MARK%1TIME with clock status %2 (not VALID): the event time may be off by the clock offset.</source>
        <translation>NovAtel MARK%1TIME 的时钟状态为 %2（非 VALID）：事件时间可能偏差一个钟差。</translation>
    </message>
    <message>
        <source>NovAtel MARK%1TIME and MARK%1POS differ by %2 ms.</source>
        <translation>NovAtel MARK%1TIME 与 MARK%1POS 相差 %2 ms。</translation>
    </message>
    <message>
        <source>NovAtel MARK%1POS and MARK%1TIME differ by %2 ms.</source>
        <translation>NovAtel MARK%1POS 与 MARK%1TIME 相差 %2 ms。</translation>
    </message>
    <message>
        <source>%1 logs with time status UNKNOWN were skipped.</source>
        <translation>时间状态为 UNKNOWN 的 %1 日志已跳过。</translation>
    </message>
    <message>
        <source>The NMEA date %1 disagrees with the date of the earlier sentences; the first date is kept.</source>
        <translation>NMEA 日期 %1 与此前语句的日期不一致；沿用最初的日期。</translation>
    </message>
    <message>
        <source>The NMEA stream has no date (no valid RMC or ZDA): times are GPS seconds of day.</source>
        <translation>NMEA 数据流中没有日期（无有效 RMC 或 ZDA）：时间按 GPS 日内秒计。</translation>
    </message>
    <message>
        <source>NMEA altitude without the geoid separation: the ellipsoidal height is unknown; the height channel is left empty.</source>
        <translation>NMEA 海拔缺少大地水准面差距：椭球高未知，高程通道留空。</translation>
    </message>
    <message>
        <source>NMEA sentences without a checksum were accepted.</source>
        <translation>已接受不带校验和的 NMEA 语句。</translation>
    </message>
    <message>
        <source>RTCM3 %1: the base station position changed; the first one is the origin of the local frame.</source>
        <translation>RTCM3 %1：基准站位置发生变化；以第一个位置作为局部坐标系原点。</translation>
    </message>
    <message>
        <source>Row skipped: %1 is empty or invalid.</source>
        <translation>已跳过该行：%1 为空或无效。</translation>
    </message>
    <message>
        <source>Row skipped: the time %1 s is repeated (also on line %2).</source>
        <translation>已跳过该行：时间 %1 s 重复（第 %2 行已有）。</translation>
    </message>
    <message>
        <source>%1 rows skipped in all.</source>
        <translation>共跳过 %1 行。</translation>
    </message>
    <message>
        <source>%1 brake trigger without an event time: the pedal event is taken at the sample time.</source>
        <translation>%1 制动触发没有事件时间：踏板事件按采样时刻取用。</translation>
    </message>
    <message>
        <source>%1 brake trigger event time %2 s does not fit (0 &lt; t ≤ %3 s): the pedal event is taken at the sample time.</source>
        <translation>%1 制动触发事件时间 %2 s 不在合理范围内（应大于 0 且不超过 %3 s）：踏板事件按采样时刻取用。</translation>
    </message>
    <message>
        <source>The date in the VBO header is invalid.</source>
        <translation>VBO 文件头中的日期无效。</translation>
    </message>
    <message>
        <source>The VBO [column names] lack time, latitude or longitude.</source>
        <translation>VBO 的 [column names] 缺少时间、纬度或经度列。</translation>
    </message>
    <message>
        <source>VBO row rejected: %1 of %2 columns; time, latitude or longitude unreadable.</source>
        <translation>VBO 数据行被拒收：仅 %1/%2 列，时间、纬度或经度无法读取。</translation>
    </message>
    <message>
        <source>The %1 file has no date: times are GPS seconds of day.</source>
        <translation>%1 文件中没有日期：时间按 GPS 日内秒计。</translation>
    </message>
    <message>
        <source>VBB sample rejected: time, latitude or longitude out of range.</source>
        <translation>VBB 采样被拒收：时间、纬度或经度超出范围。</translation>
    </message>
    <message>
        <source>A pedal event without a valid time was ignored.</source>
        <translation>已忽略一个没有有效时间的踏板事件。</translation>
    </message>
    <message>
        <source>The pedal event at %1 s was ignored: it falls inside the run that started at %2 s.</source>
        <translation>已忽略 %1 s 处的踏板事件：它位于 %2 s 开始的制动过程之内。</translation>
    </message>
    <message>
        <source>%1 epochs without time, position or speed, or out of time order, were not evaluated.</source>
        <translation>%1 个缺少时间、位置或速度，或时间顺序错乱的历元未参与评价。</translation>
    </message>
    <message>
        <source>Deviation</source>
        <translation>偏离</translation>
    </message>
    <message>
        <source>Started by a trigger, not by the brake pedal switch (GB/T 44415-2024 5.4.2.4)</source>
        <translation>由所选触发方式而非制动踏板开关确定制动起始（GB/T 44415-2024 5.4.2.4）</translation>
    </message>
    <message>
        <source>The log holds no brake-pedal event: connect the pedal switch to the receiver&apos;s event input (GB/T 44415-2024 5.4.2.4). To evaluate this log anyway, choose a trigger under &quot;Start of the run&quot; in the inspection form and open the log again: the deceleration above a threshold. Such runs are listed as a deviation.</source>
        <translation>记录中没有制动踏板促动信号：请将制动踏板开关接到接收机的事件输入端（GB/T 44415-2024 5.4.2.4）。如仍要评价这份记录，请在检验表单的“制动起始触发”中选择触发方式后重新打开该记录：减速度超过阈值。这样的试验列为偏离。</translation>
    </message>
    <message>
        <source>The log holds no brake-pedal event: connect the pedal switch to the receiver&apos;s event input (GB/T 44415-2024 5.4.2.4). To evaluate this log anyway, choose a trigger under &quot;Start of the run&quot; in the inspection form and open the log again: a channel of the log above a threshold (%1) or the deceleration. Such runs are listed as a deviation.</source>
        <translation>记录中没有制动踏板促动信号：请将制动踏板开关接到接收机的事件输入端（GB/T 44415-2024 5.4.2.4）。如仍要评价这份记录，请在检验表单的“制动起始触发”中选择触发方式后重新打开该记录：记录中某个通道超过阈值（%1），或减速度超过阈值。这样的试验列为偏离。</translation>
    </message>
    <message>
        <source>The trigger &quot;%1&quot; is not understood: write CHANNEL&gt;VALUE or decel&gt;VALUE (e.g. Brake_Pressure_Front&gt;2, decel&gt;3).</source>
        <translation>无法识别触发方式“%1”：请写成 通道名&gt;阈值 或 decel&gt;阈值（例如 Brake_Pressure_Front&gt;2、decel&gt;3）。</translation>
    </message>
    <message>
        <source>The trigger &quot;%1&quot;: its threshold &quot;%2&quot; is not a number (for the deceleration: a value in m/s² greater than 0).</source>
        <translation>触发方式“%1”：阈值“%2”不是数值（减速度阈值须大于 0）。</translation>
    </message>
    <message>
        <source>The trigger channel &quot;%1&quot; is not in the log. Channels in the log: %2.</source>
        <translation>记录中没有触发通道“%1”。记录中的通道：%2。</translation>
    </message>
    <message>
        <source>The trigger channel &quot;%1&quot; is not in the log: it holds no further channel; choose the deceleration as the trigger.</source>
        <translation>记录中没有触发通道“%1”：该记录没有其他通道，请选择减速度作为触发方式。</translation>
    </message>
    <message>
        <source>The trigger %1 found no run: the value never rises above the threshold after being at or below it (highest %2).</source>
        <translation>触发方式 %1 未找到制动过程：数值在不高于阈值之后从未上升超过阈值（最大值 %2）。</translation>
    </message>
    <message>
        <source>The trigger %1 found no run: the value never rises above the threshold after being at or below it.</source>
        <translation>触发方式 %1 未找到制动过程：数值在不高于阈值之后从未上升超过阈值。</translation>
    </message>
    <message>
        <source>The receiver profile does not fit this log: field %2 of the %1 sentence should hold the %3, but it holds “%4”.</source>
        <translation>接收机配置文件与本记录不符：%1 语句的第 %2 个字段应为 %3，实际为“%4”。</translation>
    </message>
    <message>
        <source>The receiver profile “%1” does not fit this log: it holds no %2 sentence.</source>
        <translation>接收机配置文件“%1”与本记录不符：记录中没有 %2 语句。</translation>
    </message>
    <message>
        <source>Run started by a channel of the log rising above %1, not by the brake pedal switch on the receiver&apos;s event input (GB/T 44415-2024 5.4.2.4).</source>
        <translation>本次制动的起始由记录通道上升超过 %1 触发，而不是由接入接收机事件输入端的制动踏板开关触发（GB/T 44415-2024 5.4.2.4）。</translation>
    </message>
    <message>
        <source>Run started by the deceleration rising above %1, not by the brake pedal switch on the receiver&apos;s event input (GB/T 44415-2024 5.4.2.4): t_a0 is later than the pedal&apos;s.</source>
        <translation>本次制动的起始由减速度上升超过 %1 触发，而不是由接入接收机事件输入端的制动踏板开关触发（GB/T 44415-2024 5.4.2.4）：t_a0 晚于踩下踏板的时刻。</translation>
    </message>
    <message>
        <source>Instruments calibrated and within validity</source>
        <translation>仪器已校准且在有效期内</translation>
    </message>
    <message>
        <source>Receiver&apos;s certified maximum errors</source>
        <translation>接收机校准证书的最大允许误差</translation>
    </message>
    <message>
        <source>BeiDou and multi-frequency signals</source>
        <translation>北斗及多频信号</translation>
    </message>
    <message>
        <source>Pedal switch or force meter</source>
        <translation>踏板触发开关或踏板作用力计</translation>
    </message>
    <message>
        <source>Preparation of the test</source>
        <translation>试验准备</translation>
    </message>
    <message>
        <source>Not recorded</source>
        <translation>未记录</translation>
    </message>
    <message>
        <source>time</source>
        <translation>时间</translation>
    </message>
    <message>
        <source>speed</source>
        <translation>速度</translation>
    </message>
    <message>
        <source>position</source>
        <translation>位置</translation>
    </message>
    <message>
        <source>heading</source>
        <translation>航向</translation>
    </message>
    <message>
        <source>trigger force</source>
        <translation>触发力</translation>
    </message>
    <message>
        <source>switch delay</source>
        <translation>开关延迟</translation>
    </message>
    <message>
        <source>force error</source>
        <translation>作用力误差</translation>
    </message>
    <message>
        <source>; </source>
        <translation>；</translation>
    </message>
    <message>
        <source>%1 not recorded</source>
        <translation>%1未记录</translation>
    </message>
    <message>
        <source>%1 is not a date of the form YYYY-MM-DD.</source>
        <translation>%1 不是“年-月-日”格式的日期（如 2026-03-01）。</translation>
    </message>
    <message>
        <source>%1 lacks the entry “%2”.</source>
        <translation>%1 缺少“%2”一项。</translation>
    </message>
    <message>
        <source>%1 is longer than %2 characters.</source>
        <translation>%1 超过 %2 个字符。</translation>
    </message>
    <message>
        <source>This file is not an instrument register: %1</source>
        <translation>此文件不是仪器台账表：%1</translation>
    </message>
    <message>
        <source>This file is not an instrument register: it has no list “instruments”.</source>
        <translation>此文件不是仪器台账表：缺少仪器列表。</translation>
    </message>
    <message>
        <source>The instrument register holds more than %1 instruments.</source>
        <translation>仪器台账表中的仪器超过 %1 台。</translation>
    </message>
    <message>
        <source>Two instruments in service have the serial number %1.</source>
        <translation>两台在用仪器的序列号同为 %1。</translation>
    </message>
    <message>
        <source>No instrument register: the instruments and their calibration are not recorded (ISO/IEC 17025 6.4).</source>
        <translation>无仪器台账表：未记录所用仪器及其校准情况（ISO/IEC 17025 6.4）。</translation>
    </message>
    <message>
        <source>The instrument register holds %1 receivers and neither the log nor the chosen receiver serial number names one of them.</source>
        <translation>仪器台账表中有 %1 台接收机，数据记录和所选接收机序列号均未指明其中一台。</translation>
    </message>
    <message>
        <source>No test date: the calibration certificates cannot be judged.</source>
        <translation>无试验日期：无法判断校准证书是否有效。</translation>
    </message>
    <message>
        <source>Not in the instrument register: %1.</source>
        <translation>不在仪器台账表中：%1。</translation>
    </message>
    <message>
        <source>Calibration certificate not valid on the test date: %1.</source>
        <translation>校准证书在试验日无效：%1。</translation>
    </message>
    <message>
        <source>Calibration certificate expired %1 day(s) before the test: %2.</source>
        <translation>校准证书已于试验前 %1 天过期：%2。</translation>
    </message>
    <message>
        <source>No calibration certificate valid on the test date (none with number and validity, or one issued after the test): %1.</source>
        <translation>检验日无有效校准证书（未登记证书编号及有效期，或证书在检验日之后出具）：%1。</translation>
    </message>
    <message>
        <source>Calibration certificate expires in %1 day(s): %2.</source>
        <translation>校准证书将于 %1 天后到期：%2。</translation>
    </message>
    <message>
        <source>The receiver&apos;s certificate states no maximum error (GB/T 44415-2024 5.4.1.5 Table 1).</source>
        <translation>接收机校准证书未给出最大允许误差（GB/T 44415-2024 5.4.1.5 表 1）。</translation>
    </message>
    <message>
        <source>Certified maximum error above GB/T 44415-2024 Table 1 (%1 of the allowed): %2.</source>
        <translation>校准证书的最大允许误差超出 GB/T 44415-2024 表 1（为允许值的 %1）：%2。</translation>
    </message>
    <message>
        <source>The signals used are recorded neither in the log nor in the instrument register (5.4.1.1).</source>
        <translation>数据记录和仪器台账表均未给出所用信号（5.4.1.1）。</translation>
    </message>
    <message>
        <source>BeiDou not used (5.4.1.1); constellations: %1.</source>
        <translation>未使用北斗（5.4.1.1）；所用星座：%1。</translation>
    </message>
    <message>
        <source>none</source>
        <translation>无</translation>
    </message>
    <message>
        <source>Not multi-frequency (5.4.1.1): at most %1 band(s) of one constellation: %2.</source>
        <translation>非多频（5.4.1.1）：单一星座至多 %1 个频点：%2。</translation>
    </message>
    <message>
        <source>No pedal switch or force meter with trigger force, delay or force error in the instrument register (5.4.2).</source>
        <translation>仪器台账表中无注明触发力、延迟或作用力误差的踏板触发开关或踏板作用力计（5.4.2）。</translation>
    </message>
    <message>
        <source>Pedal device outside GB/T 44415-2024 5.4.2 (%1 of the limit): %2.</source>
        <translation>踏板装置不符合 GB/T 44415-2024 5.4.2（为限值的 %1）：%2。</translation>
    </message>
    <message>
        <source>Preparation not done: %1.</source>
        <translation>试验准备未完成：%1。</translation>
    </message>
    <message>
        <source>Preparation not answered: %1.</source>
        <translation>试验准备未填写：%1。</translation>
    </message>
    <message>
        <source>%1 not recorded: %2</source>
        <translation>%1未记录：%2</translation>
    </message>
    <message>
        <source>The server address setting &apos;%1&apos; is not taken.</source>
        <translation>不接受服务器地址中的设置“%1”。</translation>
    </message>
    <message>
        <source>The certificate file %2 (%1) cannot be read.</source>
        <translation>无法读取证书文件 %2（%1）。</translation>
    </message>
    <message>
        <source>The client key %1 can be read or changed by other users: make it readable by its owner only.</source>
        <translation>其他用户可以读取或修改客户端密钥 %1：请将其设为仅所有者可读。</translation>
    </message>
    <message>
        <source>The archive server %1 offers no encrypted connection: ask the station&apos;s IT to turn TLS on.</source>
        <translation>档案服务器 %1 不提供加密连接：请本站信息管理人员在服务器上启用加密。</translation>
    </message>
    <message>
        <source>The archive server %1 was refused: its certificate is not signed by the station&apos;s CA certificate %2. This may not be the station&apos;s server.</source>
        <translation>已拒绝档案服务器 %1：其证书不是由本站根证书 %2 签发的。这可能不是本站的服务器。</translation>
    </message>
    <message>
        <source>The archive server %1 was refused: its certificate is for another host name than %2.</source>
        <translation>已拒绝档案服务器 %1：其证书所属的主机名不是 %2。</translation>
    </message>
    <message>
        <source>The archive server %1 was refused: its certificate has expired or is not yet valid.</source>
        <translation>已拒绝档案服务器 %1：其证书已过期或尚未生效。</translation>
    </message>
    <message>
        <source>The archive server %1 refused the client certificate of %2.</source>
        <translation>档案服务器 %1 拒绝了 %2 的客户端证书。</translation>
    </message>
    <message>
        <source>Wrong passphrase for the station key %1.</source>
        <translation>本站密钥 %1 的口令不正确。</translation>
    </message>
    <message>
        <source>The station key %1 is stored without a passphrase: whoever copies the file can seal records. Protect it with a passphrase.</source>
        <translation>本站密钥 %1 未用口令保护：任何复制该文件的人都能为记录盖章。请用口令加以保护。</translation>
    </message>
    <message>
        <source>The two passphrases differ.</source>
        <translation>两次输入的口令不一致。</translation>
    </message>
    <message>
        <source>The passphrase must have at least %1 characters.</source>
        <translation>口令至少需要 %1 个字符。</translation>
    </message>
    <message>
        <source>The station key %1 is protected by a passphrase already.</source>
        <translation>本站密钥 %1 已受口令保护。</translation>
    </message>
    <message>
        <source>%1 is %3 bytes long: BrakeLab takes at most %2 bytes.</source>
        <translation>%1 大小为 %3 字节：BrakeLab 最多接受 %2 字节。</translation>
    </message>
    <message>
        <source>%1 has %3 characters: BrakeLab takes at most %2.</source>
        <translation>%1 有 %3 个字符：BrakeLab 最多接受 %2 个。</translation>
    </message>
    <message>
        <source>The connection to the archive server %1 would not be encrypted and verified. A server on another machine needs sslmode=verify-full and the station&apos;s CA certificate: set them in Preferences.</source>
        <translation>与档案服务器 %1 的连接不会加密，也不会验证服务器身份。连接其他计算机上的服务器时，必须加密并用本站的根证书验证服务器：请在首选项中设置。</translation>
    </message>
    <message>
        <source>The archive server %1 asks %2 for a client certificate: set the certificate and its key in Preferences.</source>
        <translation>档案服务器 %1 要求 %2 提供客户端证书：请在首选项中设置证书及其密钥。</translation>
    </message>
    <message>
        <source>%1 is not UTF-8 text without NUL characters (at byte %2).</source>
        <translation>%1 不是不含空字符的 UTF-8 文本（位于第 %2 字节）。</translation>
    </message>
    <message>
        <source>The station key %1 is damaged: its parts do not match. Restore it from its backup.</source>
        <translation>本站密钥 %1 已损坏：其各部分互不相符。请从备份中恢复。</translation>
    </message>
    <message>
        <source>The station key %1 is protected by a passphrase, and it has not been entered: BrakeLab asks for it after the start and after Preferences.</source>
        <translation>本站密钥 %1 受口令保护，但尚未输入口令：BrakeLab 在启动后以及关闭“首选项”后会询问口令。</translation>
    </message>
    <message>
        <source>Plate number</source>
        <translation>号牌号码</translation>
    </message>
    <message>
        <source>Vehicle identification number</source>
        <translation>车辆识别代号</translation>
    </message>
    <message>
        <source>Make and model</source>
        <translation>厂牌型号</translation>
    </message>
    <message>
        <source>Operator</source>
        <translation>检验员</translation>
    </message>
    <message>
        <source>Test site</source>
        <translation>试验地点</translation>
    </message>
    <message>
        <source>Station</source>
        <translation>检验机构</translation>
    </message>
    <message>
        <source>Reviewer</source>
        <translation>审核人</translation>
    </message>
    <message>
        <source>%1 must be 0 (the adaptive number of trials) or a whole number from %2 to %3.</source>
        <translation>%1 必须为 0（自适应试验次数）或 %2 至 %3 之间的整数。</translation>
    </message>
    <message>
        <source>valid on the test date</source>
        <translation>试验日在有效期内</translation>
    </message>
    <message>
        <source>within Table 1</source>
        <translation>不超过表 1</translation>
    </message>
    <message>
        <source>BDS, ≥ 2 frequency bands</source>
        <translation>北斗，≥ 2 个频点</translation>
    </message>
    <message>
        <source>within 5.4.2.1-5.4.2.3</source>
        <translation>符合 5.4.2.1～5.4.2.3</translation>
    </message>
    <message>
        <source>each item met or not applicable</source>
        <translation>各项符合或不适用</translation>
    </message>
    <message>
        <source>Gap-free recording before the pedal</source>
        <translation>踏板促动前连续记录时长</translation>
    </message>
    <message>
        <source>Only %1 recorded before the pedal (required %2)</source>
        <translation>踏板促动前仅记录 %1（要求 %2）</translation>
    </message>
    <message>
        <source>Judged over the %1 recorded before the pedal instead of %2 (6.3.4).</source>
        <translation>仅按踏板促动前记录的 %1 判定，而非 %2（6.3.4）。</translation>
    </message>
</context>
<context>
    <name>brakelab::ui::LivePanel</name>
    <message>
        <source>Recording folder</source>
        <translation>记录文件夹</translation>
    </message>
    <message>
        <source>Choose the receiver&apos;s serial port first.</source>
        <translation>请先选择接收机的串口。</translation>
    </message>
    <message>
        <source>The recording folder %1 cannot be created.</source>
        <translation>无法创建记录文件夹 %1。</translation>
    </message>
    <message>
        <source>The recorder could not be started.</source>
        <translation>记录器无法启动。</translation>
    </message>
    <message>
        <source>Recording started: %1</source>
        <translation>开始记录：%1</translation>
    </message>
    <message>
        <source>Recording stopped with an error: %1</source>
        <translation>记录因错误停止：%1</translation>
    </message>
    <message>
        <source>Recording stopped; the journal is closed.</source>
        <translation>记录已停止，原始数据日志已关闭。</translation>
    </message>
    <message>
        <source>No fix</source>
        <translation>无定位</translation>
    </message>
    <message>
        <source>Single point (no corrections)</source>
        <translation>单点定位（无差分改正）</translation>
    </message>
    <message>
        <source>Differential (DGNSS)</source>
        <translation>差分定位（DGNSS）</translation>
    </message>
    <message>
        <source>PPS</source>
        <translation>PPS</translation>
    </message>
    <message>
        <source>RTK fixed</source>
        <translation>RTK 固定解</translation>
    </message>
    <message>
        <source>RTK float</source>
        <translation>RTK 浮点解</translation>
    </message>
    <message>
        <source>Dead reckoning</source>
        <translation>航位推算</translation>
    </message>
    <message>
        <source>Manual input</source>
        <translation>手动输入</translation>
    </message>
    <message>
        <source>Simulated</source>
        <translation>模拟</translation>
    </message>
    <message>
        <source>Unknown (%1)</source>
        <translation>未知（%1）</translation>
    </message>
    <message>
        <source>Starting…</source>
        <translation>正在启动…</translation>
    </message>
    <message>
        <source>Not recording</source>
        <translation>未在记录</translation>
    </message>
    <message>
        <source>Waiting for %1…</source>
        <translation>等待 %1…</translation>
    </message>
    <message>
        <source>Recording from %1 at %2 Bd</source>
        <translation>正在从 %1 记录，波特率 %2</translation>
    </message>
    <message>
        <source>Link lost, reconnecting to %1…</source>
        <translation>连接中断，正在重新连接 %1…</translation>
    </message>
    <message>
        <source>Cannot open %1</source>
        <translation>无法打开 %1</translation>
    </message>
    <message>
        <source>%1 (%2)</source>
        <translation>%1（%2）</translation>
    </message>
    <message>
        <source>%1 Hz</source>
        <translation>%1 Hz</translation>
    </message>
    <message>
        <source>Waiting for the pedal</source>
        <translation>等待踩下制动踏板</translation>
    </message>
    <message>
        <source>Braking</source>
        <translation>制动中</translation>
    </message>
    <message>
        <source>Standstill, run ends shortly</source>
        <translation>已停车，本次制动即将结束</translation>
    </message>
    <message>
        <source>%1 epochs, %2 pedal events, %3 runs, %4 notices</source>
        <translation>%1 个历元，%2 次制动踏板信号，%3 次制动，%4 条提示</translation>
    </message>
    <message>
        <source>Receiver disconnected: reconnecting, the journal continues.</source>
        <translation>接收机已断开：正在重新连接，原始数据日志继续记录。</translation>
    </message>
    <message>
        <source>Bytes arrive but nothing decodes: check the baud rate and the receiver&apos;s output messages.</source>
        <translation>收到数据但无法解码：请检查波特率和接收机的输出语句。</translation>
    </message>
    <message>
        <source>No epoch for %1.</source>
        <translation>已 %1 未收到历元。</translation>
    </message>
    <message>
        <source>Update rate %1 Hz is below 20 Hz (GB/T 44415 5.4.1.3).</source>
        <translation>更新速率 %1 Hz 低于 20 Hz（GB/T 44415 5.4.1.3）。</translation>
    </message>
    <message>
        <source>The fix is not RTK fixed (%1): runs now are not valid (6.2.6).</source>
        <translation>当前不是 RTK 固定解（%1）：此时的制动试验无效（6.2.6）。</translation>
    </message>
    <message>
        <source>No brake pedal event input seen yet: check the pedal switch on the receiver&apos;s event input.</source>
        <translation>尚未收到制动踏板信号：请检查接收机事件输入端的制动踏板开关。</translation>
    </message>
    <message>
        <source>Stop without pedal event from %1 (mean deceleration %2): not evaluated, no run is guessed.</source>
        <translation>无制动踏板信号的停车（从 %1，平均减速度 %2）：不予评价，不推测制动过程。</translation>
    </message>
    <message>
        <source>Was the brake pedal switch pressed?</source>
        <translation>制动踏板开关是否被踩下？</translation>
    </message>
    <message>
        <source>No pedal event has been seen in this session: is the pedal switch connected?</source>
        <translation>本次记录中从未收到制动踏板信号：制动踏板开关是否已连接？</translation>
    </message>
    <message>
        <source>The fix left RTK fixed.</source>
        <translation>定位状态已脱离 RTK 固定解。</translation>
    </message>
    <message>
        <source>The receiver link was lost and reopened; the gap is marked in the journal.</source>
        <translation>与接收机的连接曾中断并已恢复；中断处已在原始数据日志中标记。</translation>
    </message>
    <message>
        <source>Receiver</source>
        <translation>接收机</translation>
    </message>
    <message>
        <source>Status</source>
        <translation>状态</translation>
    </message>
    <message>
        <source>Port</source>
        <translation>串口</translation>
    </message>
    <message>
        <source>Baud rate</source>
        <translation>波特率</translation>
    </message>
    <message>
        <source>Folder</source>
        <translation>文件夹</translation>
    </message>
    <message>
        <source>Refresh the list of serial ports</source>
        <translation>刷新串口列表</translation>
    </message>
    <message>
        <source>Choose the recording folder (each recording gets a subfolder)</source>
        <translation>选择记录文件夹（每次记录建立一个子文件夹）</translation>
    </message>
    <message>
        <source>Start recording</source>
        <translation>开始记录</translation>
    </message>
    <message>
        <source>Stop</source>
        <translation>停止</translation>
    </message>
    <message>
        <source>Connection</source>
        <translation>连接</translation>
    </message>
    <message>
        <source>Fix</source>
        <translation>定位状态</translation>
    </message>
    <message>
        <source>Satellites</source>
        <translation>卫星数</translation>
    </message>
    <message>
        <source>Update rate</source>
        <translation>更新速率</translation>
    </message>
    <message>
        <source>Correction age</source>
        <translation>差分龄期</translation>
    </message>
    <message>
        <source>Speed</source>
        <translation>速度</translation>
    </message>
    <message>
        <source>Heading</source>
        <translation>航向</translation>
    </message>
    <message>
        <source>Since last epoch</source>
        <translation>距上一历元</translation>
    </message>
    <message>
        <source>Run</source>
        <translation>制动过程</translation>
    </message>
    <message>
        <source>Received</source>
        <translation>已接收</translation>
    </message>
    <message>
        <source>Recording</source>
        <translation>记录</translation>
    </message>
    <message>
        <source>Live speed (last 60 s)</source>
        <translation>实时速度（最近 60 s）</translation>
    </message>
    <message>
        <source>Notices</source>
        <translation>提示</translation>
    </message>
    <message>
        <source>No USB details (a built-in serial port or a virtual one)</source>
        <translation>无 USB 信息（内置串口或虚拟串口）</translation>
    </message>
    <message>
        <source>No serial port found: plug the receiver in, then refresh the list.</source>
        <translation>未找到串口：请连接接收机，然后刷新列表。</translation>
    </message>
    <message>
        <source>Not in the list of ports: the name is used as typed.</source>
        <translation>不在串口列表中：按输入的名称打开。</translation>
    </message>
    <message>
        <source>serial number %1</source>
        <translation>序列号 %1</translation>
    </message>
    <message>
        <source>USB %1:%2</source>
        <translation>USB %1:%2</translation>
    </message>
    <message>
        <source>Permission denied on %1: this user may not open it (%2).</source>
        <translation>无权限打开 %1：当前用户不能打开该设备（%2）。</translation>
    </message>
    <message>
        <source>Permission denied on %1: this user was added to the group “%2”, but this login started before that. Log out and log in again (or restart the computer), then start the recording again.</source>
        <translation>无权限打开 %1：当前用户已加入用户组“%2”，但本次登录早于加入。请注销并重新登录（或重启计算机），然后重新开始记录。</translation>
    </message>
    <message>
        <source>Permission denied on %1: the port belongs to the group “%2” and this user is not in it. In a terminal run
    sudo usermod -aG %2 $USER
then log out and log in again (or restart the computer), then start the recording again.</source>
        <translation>无权限打开 %1：该串口属于用户组“%2”，当前用户不在该组中。请在终端中运行
    sudo usermod -aG %2 $USER
然后注销并重新登录（或重启计算机），再重新开始记录。</translation>
    </message>
    <message>
        <source>%1 is in use by another program (%2, process %3). Close that program, then start the recording again.</source>
        <translation>%1 正被另一个程序占用（%2，进程 %3）。请关闭该程序，然后重新开始记录。</translation>
    </message>
    <message>
        <source>%1 is in use by another program (a terminal program, another recorder, gpsd or ModemManager). Close it, then start the recording again.</source>
        <translation>%1 正被另一个程序占用（串口终端、另一个记录程序、gpsd 或 ModemManager）。请关闭该程序，然后重新开始记录。</translation>
    </message>
    <message>
        <source>The receiver with serial number %1 is not connected. Plug it in: it is found under whatever name it gets.</source>
        <translation>序列号为 %1 的接收机未连接。请插入接收机：无论其设备名称如何都会被找到。</translation>
    </message>
    <message>
        <source>%1 does not exist: the receiver is not plugged in, or it has another name now. Plug it in and refresh the list of ports.</source>
        <translation>%1 不存在：接收机未插入，或其设备名称已改变。请插入接收机并刷新串口列表。</translation>
    </message>
    <message>
        <source>The receiver on %1 was unplugged, or its cable lost contact, at %2. Plug it in again: the recording continues, nothing received so far is lost.</source>
        <translation>%1 上的接收机于 %2 被拔出，或线缆接触不良。请重新插入：记录继续进行，已接收的数据不会丢失。</translation>
    </message>
    <message>
        <source>%1 is open, but nothing arrives: no receiver on this port? Check that the receiver is switched on, connected to this port and sends its output on it.</source>
        <translation>%1 已打开，但没有收到任何数据：该串口上没有接收机？请检查接收机是否已开机、是否连接在该串口上并在该串口输出数据。</translation>
    </message>
    <message>
        <source>Bytes arrive on %1 but nothing decodes: check the baud rate and the receiver&apos;s output messages.</source>
        <translation>%1 上有数据到达，但无法解码：请检查波特率和接收机的输出语句。</translation>
    </message>
    <message>
        <source>%1 cannot be opened: %2</source>
        <translation>无法打开 %1：%2</translation>
    </message>
    <message>
        <source>Not recording: see below</source>
        <translation>未在记录：见下方说明</translation>
    </message>
    <message>
        <source>Receiver lost: reconnecting</source>
        <translation>接收机连接中断：正在重新连接</translation>
    </message>
    <message>
        <source>Waiting for the receiver</source>
        <translation>等待接收机</translation>
    </message>
    <message>
        <source>Connected, no position yet</source>
        <translation>已连接，尚无定位</translation>
    </message>
    <message>
        <source>%1 · %2</source>
        <translation>%1 · %2</translation>
    </message>
    <message>
        <source>Initial speed v_a0</source>
        <translation>制动初速度 v_a0</translation>
    </message>
    <message>
        <source>Braking distance S</source>
        <translation>制动距离 S</translation>
    </message>
    <message>
        <source>MFDD</source>
        <translation>MFDD</translation>
    </message>
    <message>
        <source>Verdict</source>
        <translation>判定</translation>
    </message>
    <message>
        <source>Last run: none yet in this recording</source>
        <translation>上一次制动：本次记录中尚无</translation>
    </message>
    <message>
        <source>Last run: none</source>
        <translation>上一次制动：无</translation>
    </message>
    <message>
        <source>Last run: run %1 of this recording</source>
        <translation>上一次制动：本次记录第 %1 次</translation>
    </message>
    <message>
        <source>Run %1: recording interrupted at %2 (receiver disconnected); not judged.</source>
        <translation>第 %1 次制动：记录于 %2 中断（接收机断开），不作判定。</translation>
    </message>
    <message>
        <source>Run %1 could not be evaluated: %2</source>
        <translation>第 %1 次制动无法评价：%2</translation>
    </message>
    <message>
        <source>no braking run was found in its data.</source>
        <translation>其数据中没有找到制动过程。</translation>
    </message>
    <message>
        <source>The receiver&apos;s epochs do not advance in time (%1, after %2): they are not used. Was the receiver restarted or another one plugged in? Stop and start the recording.</source>
        <translation>接收机历元的时间没有向前推进（%1，在 %2 之后）：这些历元未被采用。接收机是否重启过或换接了另一台？请停止并重新开始记录。</translation>
    </message>
</context>
<context>
    <name>brakelab::ui::LiveSpeedChart</name>
    <message>
        <source>Time before the last epoch (s)</source>
        <translation>距最新历元的时间（s）</translation>
    </message>
    <message>
        <source>Speed (%1)</source>
        <translation>速度（%1）</translation>
    </message>
</context>
<context>
    <name>brakelab::ui::MainWindow</name>
    <message>
        <source>&amp;File</source>
        <translation>文件(&amp;F)</translation>
    </message>
    <message>
        <source>Open &amp;recent</source>
        <translation>最近打开(&amp;R)</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>视图(&amp;V)</translation>
    </message>
    <message>
        <source>&amp;Settings</source>
        <translation>设置(&amp;S)</translation>
    </message>
    <message>
        <source>&amp;Language</source>
        <translation>语言(&amp;L)</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>帮助(&amp;H)</translation>
    </message>
    <message>
        <source>&amp;Open…</source>
        <translation>打开(&amp;O)…</translation>
    </message>
    <message>
        <source>Open logs or a session (several files: several runs)</source>
        <translation>打开记录文件或会话（多个文件：多次制动）</translation>
    </message>
    <message>
        <source>&amp;Save session</source>
        <translation>保存会话(&amp;S)</translation>
    </message>
    <message>
        <source>Save session &amp;as…</source>
        <translation>会话另存为(&amp;A)…</translation>
    </message>
    <message>
        <source>&amp;New session</source>
        <translation>新建会话(&amp;N)</translation>
    </message>
    <message>
        <source>&amp;Remove the selected run&apos;s file</source>
        <translation>移除所选制动过程的文件(&amp;R)</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>退出(&amp;Q)</translation>
    </message>
    <message>
        <source>Whole log</source>
        <translation>整段记录</translation>
    </message>
    <message>
        <source>Show the speed of the whole log with every pedal event</source>
        <translation>显示整段记录的车速及全部踏板促动信号</translation>
    </message>
    <message>
        <source>Reset zoom</source>
        <translation>复位缩放</translation>
    </message>
    <message>
        <source>&amp;Preferences…</source>
        <translation>首选项(&amp;P)…</translation>
    </message>
    <message>
        <source>&amp;About BrakeLab</source>
        <translation>关于 BrakeLab(&amp;A)</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>取消</translation>
    </message>
    <message>
        <source>Inspection data (GB/T 44415-2024 Table A.1)</source>
        <translation>检验记录（GB/T 44415—2024 表 A.1）</translation>
    </message>
    <message>
        <source>Open a log: File &gt; Open, drag and drop, or the command line.</source>
        <translation>打开记录文件：文件 &gt; 打开、拖放或命令行。</translation>
    </message>
    <message numerus="yes">
        <source>%n run(s) in the session</source>
        <translation>
            <numerusform>会话中共 %n 次制动</numerusform>
        </translation>
    </message>
    <message>
        <source>Cannot open the session</source>
        <translation>无法打开会话</translation>
    </message>
    <message>
        <source>%1 could not be opened: %2</source>
        <translation>无法打开 %1：%2</translation>
    </message>
    <message>
        <source>%1 is not a valid BrakeLab session.

%2</source>
        <translation>%1 不是有效的 BrakeLab 会话。

%2</translation>
    </message>
    <message>
        <source>Cannot save the session</source>
        <translation>无法保存会话</translation>
    </message>
    <message>
        <source>%1 could not be written: %2</source>
        <translation>无法写入 %1：%2</translation>
    </message>
    <message>
        <source>Session saved to %1</source>
        <translation>会话已保存到 %1</translation>
    </message>
    <message>
        <source>Some files could not be loaded</source>
        <translation>部分文件未能载入</translation>
    </message>
    <message>
        <source>Loading %1 (%2 of %3)…</source>
        <translation>正在载入 %1（第 %2 个，共 %3 个）…</translation>
    </message>
    <message>
        <source>reading</source>
        <translation>读取</translation>
    </message>
    <message>
        <source>decoding</source>
        <translation>解码</translation>
    </message>
    <message>
        <source>evaluating</source>
        <translation>计算</translation>
    </message>
    <message>
        <source>%1: the results differ from the ones saved in the session (different BrakeLab version?)</source>
        <translation>%1：结果与会话中保存的不一致（BrakeLab 版本不同？）</translation>
    </message>
    <message>
        <source>Loading cancelled</source>
        <translation>已取消载入</translation>
    </message>
    <message>
        <source>%1 changed since the session was saved (SHA-256 differs); it was not loaded.</source>
        <translation>%1 在会话保存后已被修改（SHA-256 不一致），未载入。</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1：%2</translation>
    </message>
    <message>
        <source>Runs (%1)</source>
        <translation>制动过程（%1）</translation>
    </message>
    <message>
        <source>%1, %2</source>
        <translation>%1，%2</translation>
    </message>
    <message>
        <source>Untitled session</source>
        <translation>未命名会话</translation>
    </message>
    <message>
        <source>%1[*] — BrakeLab</source>
        <translation>%1[*] — BrakeLab</translation>
    </message>
    <message>
        <source>Open logs</source>
        <translation>打开记录文件</translation>
    </message>
    <message>
        <source>Save session</source>
        <translation>保存会话</translation>
    </message>
    <message>
        <source>BrakeLab sessions (*.brakelab)</source>
        <translation>BrakeLab 会话 (*.brakelab)</translation>
    </message>
    <message>
        <source>Re-evaluate the open session with the new filtering setting?</source>
        <translation>按新的滤波设置重新计算当前会话？</translation>
    </message>
    <message>
        <source>About BrakeLab</source>
        <translation>关于 BrakeLab</translation>
    </message>
    <message>
        <source>BrakeLab %1

GNSS braking road tests after GB/T 44415-2024, judged against GB 7258-2017.
Licence: GPL-3.0-or-later.</source>
        <translation>BrakeLab %1

按 GB/T 44415—2024 进行基于全球卫星导航的机动车制动性能路试，按 GB 7258—2017 判定。
许可证：GPL-3.0-or-later。</translation>
    </message>
    <message>
        <source>Unsaved session</source>
        <translation>会话未保存</translation>
    </message>
    <message>
        <source>The session has unsaved changes. Save them?</source>
        <translation>会话有未保存的修改。是否保存？</translation>
    </message>
    <message>
        <source>Live recording</source>
        <translation>实时记录</translation>
    </message>
    <message>
        <source>Record from a GNSS receiver on a serial port; runs are evaluated as they end</source>
        <translation>从串口上的 GNSS 接收机记录；每次制动结束即进行评价</translation>
    </message>
    <message>
        <source>%1: the journal could not be marked recovered: %2</source>
        <translation>%1：无法将原始数据日志标记为已恢复：%2</translation>
    </message>
    <message numerus="yes">
        <source>Recording recovered: %n run(s) loaded</source>
        <translation>
            <numerusform>记录已恢复：载入 %n 次制动</numerusform>
        </translation>
    </message>
    <message>
        <source>Live run %1</source>
        <translation>实时制动 %1</translation>
    </message>
    <message>
        <source>Live run %1 evaluated and added to the session</source>
        <translation>实时制动 %1 已评价并加入会话</translation>
    </message>
    <message>
        <source>Recover recording</source>
        <translation>恢复记录</translation>
    </message>
    <message>
        <source>The recording in %1 was not closed cleanly (%2 bytes received%3). The program or the computer stopped while recording; every byte received is in its journal.

Recover it now and load its runs into the session?</source>
        <translation>%1 中的记录未正常关闭（已接收 %2 字节%3）。记录过程中程序或计算机意外停止；收到的每个字节都保存在原始数据日志中。

现在恢复该记录并将其中的制动过程载入会话吗？</translation>
    </message>
    <message>
        <source>, started %1</source>
        <translation>，开始于 %1</translation>
    </message>
    <message numerus="yes">
        <source>Re-evaluating %n run(s)…</source>
        <translation>
            <numerusform>正在重新计算 %n 次制动…</numerusform>
        </translation>
    </message>
    <message>
        <source>Stop the Monte Carlo evaluation: the uncertainties are then those of the law of propagation (GUM).</source>
        <translation>停止蒙特卡洛评定：不确定度改用传播律（GUM）的结果。</translation>
    </message>
    <message numerus="yes">
        <source>Monte Carlo uncertainty of %n run(s)…</source>
        <translation>
            <numerusform>%n 次试验的蒙特卡洛不确定度评定…</numerusform>
        </translation>
    </message>
    <message>
        <source>Monte Carlo evaluation cancelled: the uncertainties shown are those of the law of propagation (GUM).</source>
        <translation>蒙特卡洛评定已取消：所示不确定度为传播律（GUM）的结果。</translation>
    </message>
    <message>
        <source>Preferences</source>
        <translation>首选项</translation>
    </message>
    <message>
        <source>Re-evaluate the open session with the new filtering and measurement uncertainty settings?</source>
        <translation>是否用新的滤波和测量不确定度设置重新评价当前会话？</translation>
    </message>
    <message>
        <source>Re-evaluate the open session with the new measurement uncertainty settings?</source>
        <translation>是否用新的测量不确定度设置重新评价当前会话？</translation>
    </message>
    <message>
        <source>Archived test %1</source>
        <translation>存档检验 %1</translation>
    </message>
    <message>
        <source>The session has unsaved changes, and a recording is running. The recording is stopped first; a run in progress is added to the session.

Save the session?</source>
        <translation>会话有未保存的修改，且正在实时记录。将先停止记录；正在进行的制动过程会加入会话。

是否保存会话？</translation>
    </message>
    <message>
        <source>A recording is running. Stop it and quit?</source>
        <translation>正在实时记录。是否停止记录并退出？</translation>
    </message>
    <message>
        <source>Recording</source>
        <translation>实时记录</translation>
    </message>
    <message>
        <source>The session has unsaved changes. Save them before the session is replaced?</source>
        <translation>会话有未保存的修改。替换会话前是否保存？</translation>
    </message>
    <message>
        <source>%1: the run braked at %2 is not judged: recording interrupted at %3 (receiver disconnected).</source>
        <translation>%1：%2 制动的过程不作判定：记录于 %3 中断（接收机断开）。</translation>
    </message>
    <message>
        <source>Logs and sessions (%1 *.brakelab);;BrakeLab sessions (*.brakelab);;All files (*)</source>
        <translation>记录文件和会话 (%1 *.brakelab);;BrakeLab 会话 (*.brakelab);;所有文件 (*)</translation>
    </message>
    <message>
        <source>Test %1 is void since %2 (voided by %3: %4).

It is open for review. Every record printed or exported from this session is marked void on every page.</source>
        <translation>检验 %1 已于 %2 作废（作废人 %3：%4）。

现打开仅供查阅。从本会话打印或导出的每份检验记录，每页均标有“作废”字样。</translation>
    </message>
    <message>
        <source>Test %1 is void: its records are printed marked void</source>
        <translation>检验 %1 已作废：其检验记录打印时均标有“作废”</translation>
    </message>
    <message>
        <source>A void test</source>
        <translation>已作废的检验</translation>
    </message>
    <message>
        <source>Archived test %1 (void)</source>
        <translation>存档检验 %1（已作废）</translation>
    </message>
    <message numerus="yes">
        <source>%n message(s) from reading the logs, listed at the end of the results</source>
        <translation>
            <numerusform>读取记录时有 %n 条提示，列在结果末尾</numerusform>
        </translation>
    </message>
    <message>
        <source>The instrument register is the station archive&apos;s.</source>
        <translation>仪器台账与本站档案一致。</translation>
    </message>
    <message numerus="yes">
        <source>The instrument register was saved to the station archive (%n instrument(s) with a new version).</source>
        <translation>
            <numerusform>仪器台账已保存到本站档案（%n 台仪器保存为新版本）。</numerusform>
        </translation>
    </message>
    <message>
        <source>Instrument register</source>
        <translation>仪器台账</translation>
    </message>
    <message>
        <source>The instrument register is kept on this computer and used for the evaluations, but it could not be saved to the station archive; it is saved there at the next chance.</source>
        <translation>仪器台账已保存在本机并用于评价，但未能保存到本站档案；将在下次连接档案时保存。</translation>
    </message>
    <message>
        <source>Your changes to the instrument register are kept on this computer only: only a supervisor changes the station server&apos;s register.</source>
        <translation>您对仪器台账的更改只保存在本机：本站服务器上的仪器台账只有技术负责人可以更改。</translation>
    </message>
    <message>
        <source>The instrument register was read from the station archive.</source>
        <translation>已从本站档案读取仪器台账。</translation>
    </message>
    <message>
        <source>Evaluating runs: %1 of %2</source>
        <translation>正在计算制动：第 %1 次，共 %2 次</translation>
    </message>
</context>
<context>
    <name>brakelab::ui::PassphraseDialog</name>
    <message>
        <source>Station key</source>
        <translation>本站密钥</translation>
    </message>
    <message>
        <source>The station key %1 (fingerprint %2) seals the records and the archived tests of this computer. Enter its passphrase: BrakeLab keeps the unlocked key in memory only, until it quits.

Skip: no record is sealed, and so none is issued, until the passphrase is entered (after Preferences, or at the next start).</source>
        <translation>本站密钥 %1（指纹 %2）为本机的记录和存档检验加盖电子印章。请输入其口令：解锁后的密钥仅保存在内存中，直到 BrakeLab 退出。

跳过：在输入口令之前（关闭“首选项”后或下次启动时），不为任何记录加盖印章，因此也不出具任何记录。</translation>
    </message>
    <message>
        <source>Passphrase</source>
        <translation>口令</translation>
    </message>
    <message>
        <source>Unlock</source>
        <translation>解锁</translation>
    </message>
    <message>
        <source>Skip</source>
        <translation>跳过</translation>
    </message>
    <message>
        <source>Protect the station key</source>
        <translation>保护本站密钥</translation>
    </message>
    <message>
        <source>The station key %1 (fingerprint %2) is stored without a passphrase: whoever copies the file can seal records. Choose a passphrase of at least %3 characters; BrakeLab asks for it once after each start.</source>
        <translation>本站密钥 %1（指纹 %2）未用口令保护：任何复制该文件的人都能为记录加盖电子印章。请设置至少 %3 个字符的口令；BrakeLab 每次启动后询问一次。</translation>
    </message>
    <message>
        <source>Change the passphrase</source>
        <translation>更改口令</translation>
    </message>
    <message>
        <source>Enter the current passphrase of the station key %1 (fingerprint %2), then the new one twice (at least %3 characters).</source>
        <translation>请输入本站密钥 %1（指纹 %2）的当前口令，然后输入两次新口令（至少 %3 个字符）。</translation>
    </message>
    <message>
        <source>Current passphrase</source>
        <translation>当前口令</translation>
    </message>
    <message>
        <source>New passphrase</source>
        <translation>新口令</translation>
    </message>
    <message>
        <source>Repeat the new passphrase</source>
        <translation>再次输入新口令</translation>
    </message>
    <message>
        <source>Protect</source>
        <translation>保护</translation>
    </message>
    <message>
        <source>Change</source>
        <translation>更改</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>取消</translation>
    </message>
</context>
<context>
    <name>brakelab::ui::PreparationFormWidget</name>
    <message>
        <source>Receiver</source>
        <translation>接收机</translation>
    </message>
    <message>
        <source>Pedal device</source>
        <translation>踏板装置</translation>
    </message>
    <message>
        <source>Asked once per test (GB/T 44415-2024 clause 6, site 5.2.1 and 5.2.3). A required item answered No stops the result; an item not answered is listed as not recorded.</source>
        <translation>每次检验确认一次（GB/T 44415—2024 第 6 章，场地 5.2.1 和 5.2.3）。必备项目答“否”时不出具结果；未回答的项目列为“未记录”。</translation>
    </message>
    <message>
        <source>not answered</source>
        <translation>未回答</translation>
    </message>
    <message>
        <source>Yes</source>
        <translation>是</translation>
    </message>
    <message>
        <source>No</source>
        <translation>否</translation>
    </message>
    <message>
        <source>Not applicable</source>
        <translation>不适用</translation>
    </message>
    <message>
        <source>note</source>
        <translation>备注</translation>
    </message>
    <message>
        <source>the one the log names, else the only one</source>
        <translation>记录中注明的，否则为唯一的一台</translation>
    </message>
    <message>
        <source>the only one in the register</source>
        <translation>台账中唯一的一台</translation>
    </message>
    <message>
        <source>%1 %2, serial number %3</source>
        <translation>%1 %2，出厂编号 %3</translation>
    </message>
    <message>
        <source>No instrument register: Preferences &gt; Instruments</source>
        <translation>无仪器台账：首选项 &gt; 仪器</translation>
    </message>
    <message>
        <source>%1 of %2 items answered.</source>
        <translation>已回答 %1 / %2 项。</translation>
    </message>
    <message>
        <source>%1 of %2 items answered. Not met: %3. The result is not issued.</source>
        <translation>已回答 %1 / %2 项。不符合：%3。不出具结果。</translation>
    </message>
    <message>
        <source>, </source>
        <translation>，</translation>
    </message>
</context>
<context>
    <name>brakelab::ui::ReportActions</name>
    <message>
        <source>&amp;Print record…</source>
        <translation>打印记录(&amp;P)…</translation>
    </message>
    <message>
        <source>Print pre&amp;view…</source>
        <translation>打印预览(&amp;V)…</translation>
    </message>
    <message>
        <source>Export record as &amp;PDF…</source>
        <translation>将记录导出为 PDF(&amp;P)…</translation>
    </message>
    <message>
        <source>Export results as &amp;CSV…</source>
        <translation>将结果导出为 CSV(&amp;C)…</translation>
    </message>
    <message>
        <source>Export results as &amp;JSON…</source>
        <translation>将结果导出为 JSON(&amp;J)…</translation>
    </message>
    <message>
        <source>Station and reviewer…</source>
        <translation>检验机构和审核人…</translation>
    </message>
    <message>
        <source>Print preview</source>
        <translation>打印预览</translation>
    </message>
    <message>
        <source>PDF (*.pdf)</source>
        <translation>PDF (*.pdf)</translation>
    </message>
    <message>
        <source>CSV (*.csv)</source>
        <translation>CSV (*.csv)</translation>
    </message>
    <message>
        <source>JSON (*.json)</source>
        <translation>JSON (*.json)</translation>
    </message>
    <message>
        <source>Export record as PDF</source>
        <translation>将记录导出为 PDF</translation>
    </message>
    <message>
        <source>Export results as CSV</source>
        <translation>将结果导出为 CSV</translation>
    </message>
    <message>
        <source>Export results as JSON</source>
        <translation>将结果导出为 JSON</translation>
    </message>
    <message>
        <source>Cannot write %1: %2</source>
        <translation>无法写入 %1：%2</translation>
    </message>
    <message>
        <source>Station and reviewer</source>
        <translation>检验机构和审核人</translation>
    </message>
    <message>
        <source>Inspection body</source>
        <translation>检验机构</translation>
    </message>
    <message>
        <source>Reviewer</source>
        <translation>审核人</translation>
    </message>
    <message>
        <source>Print</source>
        <translation>打印</translation>
    </message>
    <message>
        <source>The printer cannot be opened.</source>
        <translation>无法打开打印机。</translation>
    </message>
</context>
<context>
    <name>brakelab::ui::ResultsView</name>
    <message>
        <source>Item</source>
        <translation>项目</translation>
    </message>
    <message>
        <source>Value</source>
        <translation>数值</translation>
    </message>
    <message>
        <source>Limit</source>
        <translation>限值</translation>
    </message>
    <message>
        <source>Verdict</source>
        <translation>判定</translation>
    </message>
    <message>
        <source>Clause</source>
        <translation>条款</translation>
    </message>
    <message>
        <source>Open a log (File &gt; Open) or drop it here.</source>
        <translation>打开记录文件（文件 &gt; 打开）或拖放到此处。</translation>
    </message>
    <message>
        <source>Run %1: INVALID — %2</source>
        <translation>第 %1 次制动：无效 — %2</translation>
    </message>
    <message>
        <source>Run %1: PASS — valid run, every GB 7258 limit met</source>
        <translation>第 %1 次制动：合格 — 数据有效，符合 GB 7258 全部限值</translation>
    </message>
    <message>
        <source>Run %1: FAIL — %2</source>
        <translation>第 %1 次制动：不合格 — %2</translation>
    </message>
    <message>
        <source>Run %1: valid, not judged — choose a GB 7258 preset</source>
        <translation>第 %1 次制动：数据有效，未判定 — 请选择 GB 7258 限值</translation>
    </message>
    <message>
        <source>Results (GB/T 44415-2024 clause 7)</source>
        <translation>检验结果（GB/T 44415—2024 第 7 章）</translation>
    </message>
    <message>
        <source>Initial braking speed v_a0</source>
        <translation>制动初速度 v_a0</translation>
    </message>
    <message>
        <source>Braking distance S</source>
        <translation>制动距离 S</translation>
    </message>
    <message>
        <source>Mean fully developed deceleration MFDD</source>
        <translation>充分发出的平均减速度 MFDD</translation>
    </message>
    <message>
        <source>v_b = %1, v_e = %2, S_b = %3, S_e = %4</source>
        <translation>v_b = %1，v_e = %2，S_b = %3，S_e = %4</translation>
    </message>
    <message>
        <source>Brake coordination time t_r</source>
        <translation>制动协调时间 t_r</translation>
    </message>
    <message>
        <source>threshold %1 (%2)</source>
        <translation>阈值 %1（%2）</translation>
    </message>
    <message>
        <source>Corrected braking distance S_norm (at %1)</source>
        <translation>修正制动距离 S_norm（%1 下）</translation>
    </message>
    <message>
        <source>Yaw angle Δψ</source>
        <translation>横摆角 Δψ</translation>
    </message>
    <message>
        <source>ψ_a0 = %1, ψ_d = %2</source>
        <translation>ψ_a0 = %1，ψ_d = %2</translation>
    </message>
    <message>
        <source>Stop offset from the baseline d</source>
        <translation>停止位置距制动行驶基线 d</translation>
    </message>
    <message>
        <source>signed (+ left of travel): %1</source>
        <translation>带符号（行驶方向左侧为 +）：%1</translation>
    </message>
    <message>
        <source>Lateral path deviation</source>
        <translation>侧向路径偏离</translation>
    </message>
    <message>
        <source> (leaves the lane)</source>
        <translation>（出线）</translation>
    </message>
    <message>
        <source> (inside)</source>
        <translation>（未出线）</translation>
    </message>
    <message>
        <source>Lane departure Δd</source>
        <translation>车身出线量 Δd</translation>
    </message>
    <message>
        <source>W_x = %1, L = %2, W = %3</source>
        <translation>W_x = %1，L = %2，W = %3</translation>
    </message>
    <message>
        <source>Verdict, GB 7258-2017: %1</source>
        <translation>判定（GB 7258—2017）：%1</translation>
    </message>
    <message>
        <source>Verdict, GB 7258-2017: no preset chosen</source>
        <translation>判定（GB 7258—2017）：未选择限值</translation>
    </message>
    <message>
        <source>S_norm %1, MFDD %2</source>
        <translation>S_norm %1，MFDD %2</translation>
    </message>
    <message>
        <source>Overall</source>
        <translation>总评</translation>
    </message>
    <message>
        <source>Validity checks: all passed</source>
        <translation>有效性检查：全部通过</translation>
    </message>
    <message>
        <source>Validity checks: %1 not passed</source>
        <translation>有效性检查：%1 项未通过</translation>
    </message>
    <message>
        <source>Processing</source>
        <translation>数据处理</translation>
    </message>
    <message>
        <source>Filtering</source>
        <translation>滤波</translation>
    </message>
    <message>
        <source>Heading source</source>
        <translation>方位角来源</translation>
    </message>
    <message>
        <source>t_r threshold</source>
        <translation>t_r 阈值</translation>
    </message>
    <message>
        <source>Log format</source>
        <translation>记录格式</translation>
    </message>
    <message>
        <source>First epoch</source>
        <translation>第一个测量点</translation>
    </message>
    <message>
        <source>Base station message</source>
        <translation>基准站电文</translation>
    </message>
    <message>
        <source>Base station from the settings</source>
        <translation>设置中的基准站</translation>
    </message>
    <message>
        <source>From the file</source>
        <translation>取自文件</translation>
    </message>
    <message>
        <source>Unknown</source>
        <translation>未知</translation>
    </message>
    <message>
        <source>ENU origin</source>
        <translation>坐标原点（东北天）</translation>
    </message>
    <message>
        <source>Rejected messages</source>
        <translation>被拒绝的报文</translation>
    </message>
    <message>
        <source>Notes from the evaluation</source>
        <translation>计算说明</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1：%2</translation>
    </message>
    <message>
        <source>Main antenna from the vehicle centre</source>
        <translation>主天线相对车辆中心位置</translation>
    </message>
    <message>
        <source>%1 ahead, %2 left</source>
        <translation>前方 %1，左侧 %2</translation>
    </message>
    <message>
        <source> uphill</source>
        <translation>（上坡）</translation>
    </message>
    <message>
        <source> downhill</source>
        <translation>（下坡）</translation>
    </message>
    <message>
        <source>Steepest longitudinal grade (50 m)</source>
        <translation>最大纵向坡度（50 m）</translation>
    </message>
    <message>
        <source>over %1 of track</source>
        <translation>评定轨迹长度 %1</translation>
    </message>
    <message>
        <source>Deviations from the standard (ISO 15037-2 5.1): %1</source>
        <translation>与标准的偏离（ISO 15037-2 5.1）：%1 项</translation>
    </message>
    <message>
        <source>Run %1: CONDITIONAL PASS — within the limit, but the uncertainty interval reaches beyond it: %2</source>
        <translation>第 %1 次：有条件合格 — 测量值在限值内，但不确定度区间超出限值：%2</translation>
    </message>
    <message>
        <source>Run %1: CONDITIONAL FAIL — beyond the limit, but the uncertainty interval reaches inside it: %2</source>
        <translation>第 %1 次：有条件不合格 — 测量值超出限值，但不确定度区间伸入限值内：%2</translation>
    </message>
    <message>
        <source>Standard uncertainty u</source>
        <translation>标准不确定度 u</translation>
    </message>
    <message>
        <source>Coverage interval, about 95 % (Monte Carlo)</source>
        <translation>包含区间，约 95 %（蒙特卡洛法）</translation>
    </message>
    <message>
        <source>Coverage interval, about 95 % (k = 2)</source>
        <translation>包含区间，约 95 %（k = 2）</translation>
    </message>
    <message>
        <source>%1 (%2 %)</source>
        <translation>%1（%2 %）</translation>
    </message>
    <message>
        <source>Probability that the vehicle conforms</source>
        <translation>车辆符合要求的概率</translation>
    </message>
    <message>
        <source>Decision rule</source>
        <translation>判定规则</translation>
    </message>
    <message>
        <source>Simple acceptance compares the measured value with the limit. With the guard band a verdict is pass or fail only when the whole interval ± U lies on one side of the limit; otherwise it is a conditional pass or conditional fail.</source>
        <translation>简单接受以测量值与限值比较。采用保护带时，仅当整个区间 ± U 位于限值一侧才判定合格或不合格，否则为有条件合格或有条件不合格。</translation>
    </message>
    <message numerus="yes">
        <source>, %n trials</source>
        <translation>
            <numerusform>，%n 次抽样</numerusform>
        </translation>
    </message>
    <message>
        <source>Measurement uncertainty</source>
        <translation>测量不确定度</translation>
    </message>
    <message>
        <source>U = k·u with k = 2 (about 95 %). Open a figure&apos;s row for its budget.</source>
        <translation>U = k·u，k = 2（约 95 %）。展开某一测量值的行可查看其不确定度分量。</translation>
    </message>
    <message>
        <source>S_norm %1 or MFDD %2</source>
        <translation>S_norm %1 或 MFDD %2</translation>
    </message>
    <message>
        <source>Test conditions (GB/T 44415-2024 5.1, 5.2.2): none out of range</source>
        <translation>试验条件（GB/T 44415—2024 5.1、5.2.2）：均在范围内</translation>
    </message>
    <message>
        <source>Test conditions (GB/T 44415-2024 5.1, 5.2.2): %1 out of range</source>
        <translation>试验条件（GB/T 44415—2024 5.1、5.2.2）：%1 项超出范围</translation>
    </message>
    <message>
        <source>lane departure Δd not evaluable: enter the vehicle&apos;s length and width in the inspection data</source>
        <translation>车身出线量 Δd 无法评价：请在检验记录中填写车辆长度和车辆宽度</translation>
    </message>
    <message>
        <source>lane departure Δd not evaluable: enter the lane width in the inspection data</source>
        <translation>车身出线量 Δd 无法评价：请在检验记录中填写车道规定宽度</translation>
    </message>
    <message>
        <source>lane departure Δd not evaluable: no stop offset from the baseline (GB/T 44415-2024 7.7.1)</source>
        <translation>车身出线量 Δd 无法评价：无停止位置距制动行驶基线的距离（GB/T 44415—2024 7.7.1）</translation>
    </message>
    <message>
        <source>lane departure Δd not evaluable: no yaw angle (GB/T 44415-2024 7.6)</source>
        <translation>车身出线量 Δd 无法评价：无横摆角（GB/T 44415—2024 7.6）</translation>
    </message>
    <message>
        <source>lane departure Δd not evaluable</source>
        <translation>车身出线量 Δd 无法评价</translation>
    </message>
    <message>
        <source>brake coordination time t_r not evaluable</source>
        <translation>制动协调时间 t_r 无法评价</translation>
    </message>
    <message>
        <source>%1 not evaluable</source>
        <translation>%1 无法评价</translation>
    </message>
    <message>
        <source>Run %1: valid, not judged — %2</source>
        <translation>第 %1 次制动：数据有效，未判定 — %2</translation>
    </message>
    <message>
        <source>not evaluable</source>
        <translation>无法评价</translation>
    </message>
    <message>
        <source>Correction ΔS = S_norm − S</source>
        <translation>修正量 ΔS = S_norm − S</translation>
    </message>
    <message>
        <source>Distance correction from v_a0 = %1 to v&apos;0 = %2</source>
        <translation>制动距离修正量：由 v_a0 = %1 修正到 v&apos;0 = %2</translation>
    </message>
    <message>
        <source>Messages from reading the log: %1</source>
        <translation>读取记录时的提示：%1 条</translation>
    </message>
    <message>
        <source>… and %1 more (brakelab-cli analyze lists them all)</source>
        <translation>……另有 %1 条（brakelab-cli analyze 可列出全部）</translation>
    </message>
    <message>
        <source>serial number %1</source>
        <translation>序列号 %1</translation>
    </message>
    <message>
        <source>firmware %1</source>
        <translation>固件 %1</translation>
    </message>
    <message>
        <source>, </source>
        <translation>，</translation>
    </message>
    <message>
        <source>Receiver</source>
        <translation>接收机</translation>
    </message>
    <message>
        <source>Not stated in the log</source>
        <translation>记录中未注明</translation>
    </message>
    <message>
        <source>Constellations and frequencies used</source>
        <translation>使用的卫星系统与频点</translation>
    </message>
    <message>
        <source>Validity checks: all recorded ones passed, %1 not recorded</source>
        <translation>有效性检查：已记录的项目全部通过，%1 项未记录</translation>
    </message>
    <message>
        <source>Coverage interval, about 95 % (from its distribution)</source>
        <translation>包含区间，约 95 %（由其分布求得）</translation>
    </message>
</context>
<context>
    <name>brakelab::ui::RunListModel</name>
    <message>
        <source>%1, run %2 of this file</source>
        <translation>%1，该文件第 %2 次制动</translation>
    </message>
    <message>
        <source>#</source>
        <translation>序号</translation>
    </message>
    <message>
        <source>File</source>
        <translation>文件</translation>
    </message>
    <message>
        <source>v_a0 (%1)</source>
        <translation>v_a0 (%1)</translation>
    </message>
    <message>
        <source>S (m)</source>
        <translation>S (m)</translation>
    </message>
    <message>
        <source>MFDD (m/s²)</source>
        <translation>MFDD (m/s²)</translation>
    </message>
    <message>
        <source>t_r (s)</source>
        <translation>t_r (s)</translation>
    </message>
    <message>
        <source>Δd (m)</source>
        <translation>Δd (m)</translation>
    </message>
    <message>
        <source>Result</source>
        <translation>结果</translation>
    </message>
</context>
<context>
    <name>brakelab::ui::SettingsDialog</name>
    <message>
        <source>Preferences</source>
        <translation>首选项</translation>
    </message>
    <message>
        <source>Language</source>
        <translation>语言</translation>
    </message>
    <message>
        <source>None (no verdict)</source>
        <translation>无（不判定）</translation>
    </message>
    <message>
        <source>Default GB 7258 preset</source>
        <translation>默认 GB 7258 限值</translation>
    </message>
    <message>
        <source>Filtering</source>
        <translation>滤波</translation>
    </message>
    <message>
        <source>km/h (as GB/T 44415)</source>
        <translation>km/h（同 GB/T 44415）</translation>
    </message>
    <message>
        <source>m/s</source>
        <translation>m/s</translation>
    </message>
    <message>
        <source>Speed unit</source>
        <translation>车速单位</translation>
    </message>
    <message>
        <source>latitude, longitude, ellipsoidal height (empty: from the log)</source>
        <translation>纬度, 经度, 椭球高（留空：取自记录）</translation>
    </message>
    <message>
        <source>Base station</source>
        <translation>基准站</translation>
    </message>
    <message>
        <source> MB</source>
        <translation> MB</translation>
    </message>
    <message>
        <source>Logs up to this size are stored inside the session file; larger ones are referenced by path and SHA-256.</source>
        <translation>不超过此大小的记录文件保存在会话文件内；更大的文件按路径和 SHA-256 引用。</translation>
    </message>
    <message>
        <source>Embed logs in sessions up to</source>
        <translation>会话内嵌记录文件上限</translation>
    </message>
    <message>
        <source>Give latitude, longitude (degrees) and height (m), separated by commas.</source>
        <translation>请输入纬度、经度（度）和高度（m），以逗号分隔。</translation>
    </message>
    <message>
        <source>The folder of the station archive (its database and the store of logs and records), or the station&apos;s archive server as postgresql://LOGIN@HOST:PORT/DATABASE. Empty: the folder shown. The environment variable BRAKELAB_ARCHIVE takes precedence.</source>
        <translation>本站档案的文件夹（其数据库及记录文件和检验记录的存储），或本站的档案服务器，格式为 postgresql://登录账号@主机:端口/数据库。留空：使用所示文件夹。环境变量 BRAKELAB_ARCHIVE 优先。</translation>
    </message>
    <message>
        <source>Archive folder or server</source>
        <translation>档案文件夹或服务器</translation>
    </message>
    <message>
        <source>The station&apos;s archive server that this computer&apos;s archive folder is uploaded to with Sync in the Archive window. The password is not kept here: BrakeLab asks for it (or finds it in ~/.pgpass).</source>
        <translation>在“检验档案”窗口中点“同步”时，本机档案文件夹上传到的本站档案服务器。此处不保存密码：BrakeLab 会询问密码（或从 ~/.pgpass 读取）。</translation>
    </message>
    <message>
        <source>Station server for sync</source>
        <translation>同步用站服务器</translation>
    </message>
    <message>
        <source>Do not write the password into the address: BrakeLab asks for it when the server wants it.</source>
        <translation>请勿把密码写进地址：服务器需要时 BrakeLab 会询问密码。</translation>
    </message>
    <message>
        <source>Write the server as postgresql://LOGIN@HOST:PORT/DATABASE.</source>
        <translation>请按 postgresql://登录账号@主机:端口/数据库 的格式填写服务器。</translation>
    </message>
    <message>
        <source>General</source>
        <translation>常规</translation>
    </message>
    <message>
        <source>Law of propagation (GUM, JJF 1059.1)</source>
        <translation>不确定度传播律（GUM，JJF 1059.1）</translation>
    </message>
    <message>
        <source>Monte Carlo (JJF 1059.2)</source>
        <translation>蒙特卡洛法（JJF 1059.2）</translation>
    </message>
    <message>
        <source>Not evaluated</source>
        <translation>不评定</translation>
    </message>
    <message>
        <source>Method</source>
        <translation>评定方法</translation>
    </message>
    <message>
        <source>adaptive (GUM-S1 7.9)</source>
        <translation>自适应（GUM-S1 7.9）</translation>
    </message>
    <message>
        <source>Monte Carlo trials</source>
        <translation>蒙特卡洛抽样次数</translation>
    </message>
    <message>
        <source>Simple acceptance (shared risk)</source>
        <translation>简单接受（风险共担）</translation>
    </message>
    <message>
        <source>Guard band w = U (conditional pass / fail)</source>
        <translation>保护带 w = U（有条件合格/不合格）</translation>
    </message>
    <message>
        <source>ILAC-G8:09/2019: with simple acceptance the measured value is compared with the limit; with the guard band a verdict is pass or fail only when the whole interval ± U is on one side of the limit.</source>
        <translation>ILAC-G8:09/2019：简单接受以测量值与限值比较；采用保护带时，仅当整个区间 ± U 位于限值一侧才判定合格或不合格。</translation>
    </message>
    <message>
        <source>Decision rule</source>
        <translation>判定规则</translation>
    </message>
    <message>
        <source>Receiver calibration certificate (maximum permissible errors)</source>
        <translation>校准证书：最大允许误差</translation>
    </message>
    <message>
        <source> km/h</source>
        <translation> km/h</translation>
    </message>
    <message>
        <source> mm</source>
        <translation> mm</translation>
    </message>
    <message>
        <source> °</source>
        <translation> °</translation>
    </message>
    <message>
        <source> µs</source>
        <translation> µs</translation>
    </message>
    <message>
        <source> ms</source>
        <translation> ms</translation>
    </message>
    <message>
        <source>Speed</source>
        <translation>速度</translation>
    </message>
    <message>
        <source>Position</source>
        <translation>位置</translation>
    </message>
    <message>
        <source>Heading</source>
        <translation>航向</translation>
    </message>
    <message>
        <source>Time</source>
        <translation>时间</translation>
    </message>
    <message>
        <source>to</source>
        <translation>至</translation>
    </message>
    <message>
        <source>Pedal switch delay (5.4.2.3)</source>
        <translation>制动踏板开关延迟（5.4.2.3）</translation>
    </message>
    <message>
        <source>Receiver noise</source>
        <translation>接收机噪声</translation>
    </message>
    <message>
        <source>Estimated from each run&apos;s own data</source>
        <translation>由每次试验的数据估计</translation>
    </message>
    <message>
        <source>Position σ per axis</source>
        <translation>位置 σ（每轴）</translation>
    </message>
    <message>
        <source>Height σ</source>
        <translation>高程 σ</translation>
    </message>
    <message>
        <source>Speed σ</source>
        <translation>速度 σ</translation>
    </message>
    <message>
        <source>Heading σ</source>
        <translation>航向 σ</translation>
    </message>
    <message>
        <source>Table 1 values</source>
        <translation>表 1 默认值</translation>
    </message>
    <message>
        <source>The maximum permissible errors of GB/T 44415-2024 Table 1 and the pedal delay of 5.4.2.3; noise estimated from the data.</source>
        <translation>GB/T 44415-2024 表 1 的最大允许误差和 5.4.2.3 的踏板延迟；噪声由数据估计。</translation>
    </message>
    <message>
        <source>Measurement uncertainty</source>
        <translation>测量不确定度</translation>
    </message>
    <message>
        <source>none: tests are archived unsigned</source>
        <translation>无：存档的检验不签名</translation>
    </message>
    <message>
        <source>The station&apos;s key file (made with &apos;brakelab-cli keygen -o FILE&apos;): every test saved to the archive is signed with it. It must be readable by its owner only.</source>
        <translation>本站密钥文件（用“brakelab-cli keygen -o 文件”生成）：保存到档案的每项检验都用它签名。该文件只能由其所有者读取。</translation>
    </message>
    <message>
        <source>Station key file</source>
        <translation>本站密钥文件</translation>
    </message>
    <message>
        <source>System (%1)</source>
        <translation>跟随系统（%1）</translation>
    </message>
    <message>
        <source>A receiver profile tells BrakeLab how to read a sentence of the station&apos;s own instrument: which field holds the pedal event&apos;s time, and optionally position, speed, heading and fix quality. The profiles listed here are used whenever a log is opened and while recording live.</source>
        <translation>接收机配置文件说明 BrakeLab 如何读取本站仪器的专有语句：哪个字段是制动踏板事件的时间，以及（可选）位置、速度、航向和定位质量。此处列出的配置文件在打开记录和实时记录时都会使用。</translation>
    </message>
    <message>
        <source>Import…</source>
        <translation>导入…</translation>
    </message>
    <message>
        <source>Add a receiver profile (a JSON file, docs/receiver-profile.md); it is kept in this station&apos;s settings.</source>
        <translation>添加接收机配置文件（JSON 文件，见 docs/receiver-profile.md）；它保存在本站的设置中。</translation>
    </message>
    <message>
        <source>Remove</source>
        <translation>移除</translation>
    </message>
    <message>
        <source>Receivers</source>
        <translation>接收机</translation>
    </message>
    <message>
        <source>Import receiver profile</source>
        <translation>导入接收机配置文件</translation>
    </message>
    <message>
        <source>Receiver profiles (*.json)</source>
        <translation>接收机配置文件 (*.json)</translation>
    </message>
    <message>
        <source>(a profile this version cannot read)</source>
        <translation>（本版本无法读取的配置文件）</translation>
    </message>
    <message>
        <source>%1 — sentences %2</source>
        <translation>%1 — 语句 %2</translation>
    </message>
    <message>
        <source>, </source>
        <translation>，</translation>
    </message>
    <message>
        <source>%1 (%2) — sentences %3</source>
        <translation>%1（%2）— 语句 %3</translation>
    </message>
    <message>
        <source>%1 cannot be read: %2</source>
        <translation>无法读取 %1：%2</translation>
    </message>
    <message>
        <source>%1: %2</source>
        <translation>%1：%2</translation>
    </message>
    <message>
        <source>Instruments</source>
        <translation>仪器</translation>
    </message>
    <message>
        <source>Fingerprint %1. Protected by a passphrase.</source>
        <translation>指纹 %1。已受口令保护。</translation>
    </message>
    <message>
        <source>Fingerprint %1. Stored without a passphrase: whoever copies the file can seal records.</source>
        <translation>指纹 %1。未用口令保护：任何复制该文件的人都能为记录加盖电子印章。</translation>
    </message>
    <message>
        <source>Change passphrase…</source>
        <translation>更改口令…</translation>
    </message>
    <message>
        <source>Protect with a passphrase…</source>
        <translation>用口令保护…</translation>
    </message>
    <message>
        <source>Connection to the station server</source>
        <translation>与本站服务器的连接</translation>
    </message>
    <message>
        <source>Choose…</source>
        <translation>选择…</translation>
    </message>
    <message>
        <source>Certificates (*.crt *.pem);;All files (*)</source>
        <translation>证书 (*.crt *.pem);;所有文件 (*)</translation>
    </message>
    <message>
        <source>Station&apos;s CA certificate</source>
        <translation>本站根证书</translation>
    </message>
    <message>
        <source>The station&apos;s CA certificate</source>
        <translation>本站根证书</translation>
    </message>
    <message>
        <source>The certificate of the station&apos;s own certificate authority (sslrootcert): the server must show a certificate it signed, for the host name of the address.</source>
        <translation>本站自己的证书颁发机构的证书：服务器出示的证书必须由它签发，并且签发给地址中的主机名。</translation>
    </message>
    <message>
        <source>This computer&apos;s certificate</source>
        <translation>本机证书</translation>
    </message>
    <message>
        <source>A certificate the station issued to this computer&apos;s login (sslcert); optional.</source>
        <translation>本站为本机登录名签发的证书；可不填。</translation>
    </message>
    <message>
        <source>Its key</source>
        <translation>其私钥</translation>
    </message>
    <message>
        <source>The key of this computer&apos;s certificate</source>
        <translation>本机证书的私钥</translation>
    </message>
    <message>
        <source>Keys (*.key *.pem);;All files (*)</source>
        <translation>私钥 (*.key *.pem);;所有文件 (*)</translation>
    </message>
    <message>
        <source>The private key of that certificate (sslkey), readable by its owner only.</source>
        <translation>该证书的私钥，须仅其所有者可读。</translation>
    </message>
    <message>
        <source>The station&apos;s CA certificate protects against a machine that pretends to be the station&apos;s server (on the Wi-Fi of the test track, say): BrakeLab connects only to the server whose certificate the station signed, and the connection is encrypted, so nobody on the network reads the password or the tests, or changes them on the way. A server on another computer is not connected to without it. This computer&apos;s certificate and its key log in instead of a password; whoever copies the key can log in as this computer, so it must be readable by you only. A server on this computer needs none of them.</source>
        <translation>本站根证书防止有机器冒充本站服务器（例如在试验场的无线网络上）：本软件只连接证书由本站签发的服务器，并且连接是加密的，网络上的任何人都无法读取密码或检验，也无法在传输途中篡改。没有根证书，就不会连接其他计算机上的服务器。本机证书及其私钥可代替密码登录；任何人复制了私钥就能以本机身份登录，因此私钥必须仅您本人可读。本机上的服务器不需要这些文件。</translation>
    </message>
    <message>
        <source>Archive</source>
        <translation>档案</translation>
    </message>
</context>
<context>
    <name>brakelab::ui::SpeedChart</name>
    <message>
        <source>Speed</source>
        <translation>速度</translation>
    </message>
    <message>
        <source>Deceleration (filtered)</source>
        <translation>减速度（滤波后）</translation>
    </message>
    <message>
        <source>75 % MFDD</source>
        <translation>75% MFDD</translation>
    </message>
    <message>
        <source>Time after pedal (s)</source>
        <translation>踏板促动后时间 (s)</translation>
    </message>
    <message>
        <source>Time since first epoch (s)</source>
        <translation>自第一个测量点起的时间 (s)</translation>
    </message>
    <message>
        <source>Speed (%1)</source>
        <translation>车速 (%1)</translation>
    </message>
    <message>
        <source>Deceleration (m/s²)</source>
        <translation>减速度 (m/s²)</translation>
    </message>
    <message>
        <source>Run %1</source>
        <translation>第 %1 次</translation>
    </message>
    <message>
        <source>t = %1   v = %2</source>
        <translation>t = %1   v = %2</translation>
    </message>
    <message>
        <source>   a = %1</source>
        <translation>   a = %1</translation>
    </message>
</context>
<context>
    <name>brakelab::ui::TrajectoryChart</name>
    <message>
        <source>East (m)</source>
        <translation>东 (m)</translation>
    </message>
    <message>
        <source>North (m)</source>
        <translation>北 (m)</translation>
    </message>
    <message>
        <source>Path</source>
        <translation>行驶轨迹</translation>
    </message>
    <message>
        <source>Baseline</source>
        <translation>制动行驶基线</translation>
    </message>
    <message>
        <source>Virtual lane</source>
        <translation>虚拟车道</translation>
    </message>
    <message>
        <source>Vehicle at stop</source>
        <translation>停止时车身</translation>
    </message>
    <message>
        <source>Outside the lane</source>
        <translation>出线部分</translation>
    </message>
    <message>
        <source>E = %1   N = %2</source>
        <translation>东 = %1   北 = %2</translation>
    </message>
    <message>
        <source>Lateral deviation</source>
        <translation>侧向路径偏离</translation>
    </message>
    <message>
        <source>Lateral path deviation %1; lane departure Δd %2</source>
        <translation>侧向路径偏离 %1；车身出线量 Δd %2</translation>
    </message>
    <message>
        <source>End of log, no stop</source>
        <translation>记录末点</translation>
    </message>
</context>
<context>
    <name>brakelab::ui::Units</name>
    <message>
        <source>%1 days</source>
        <translation>%1 天</translation>
    </message>
    <message>
        <source>%1 frequency bands</source>
        <translation>%1 个频点</translation>
    </message>
    <message>
        <source>%1 items</source>
        <translation>%1 项</translation>
    </message>
</context>
</TS>
